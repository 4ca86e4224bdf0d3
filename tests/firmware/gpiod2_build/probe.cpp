// Links the libgpiod 2.x GpioLines and runs them against a missing chip: prints the API and the
// errors of opening it and of reading its label, exits 0 when they are as expected.
#include <cstdio>
#include <string>

#include "gpio_lines.hpp"

int main() {
    const std::string missing = "/dev/gpiochip-fxr-missing";
    std::unique_ptr<fxr::panel::GpioLines> lines;
    const fxr::panel::Problem problem = fxr::panel::GpioLines::open(missing, {25, 27, 24}, lines);
    std::string label;
    const fxr::panel::Problem label_problem = fxr::panel::GpioLines::read_label(missing, label);
    std::printf("%s: %s; %s\n", fxr::panel::GpioLines::api(), problem ? problem->c_str() : "opened",
                label_problem ? label_problem->c_str() : label.c_str());
    const std::string expected = "cannot open GPIO chip " + missing + ": No such file";
    const bool as_expected = std::string(fxr::panel::GpioLines::api()) == "libgpiod 2.x" && problem &&
                             problem->rfind(expected, 0) == 0 && label_problem &&
                             label_problem->rfind(expected, 0) == 0;
    return as_expected ? 0 : 1;
}
