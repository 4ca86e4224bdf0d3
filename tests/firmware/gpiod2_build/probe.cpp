// Links the libgpiod 2.x GpioLines and runs them against a missing chip: prints the API and the
// errors of opening it and of reading its label, exits 0 when they are as expected.
#include <cstdio>
#include <string>

#include "gpio_lines.hpp"

int main() {
    const std::string missing = "/dev/gpiochip-fxr-missing";
    std::unique_ptr<fxr::panel::GpioLines> lines;
    const fxr::host::Result<> opened = fxr::panel::GpioLines::open(missing, {25, 27, 24}, lines);
    std::string label;
    const fxr::host::Result<> labelled = fxr::panel::GpioLines::read_label(missing, label);
    std::printf("%s: %s; %s\n", fxr::panel::GpioLines::api(), opened ? "opened" : opened.error().c_str(),
                labelled ? label.c_str() : labelled.error().c_str());
    const std::string expected = "cannot open GPIO chip " + missing + ": No such file";
    const bool as_expected = std::string(fxr::panel::GpioLines::api()) == "libgpiod 2.x" && !opened &&
                             opened.error().rfind(expected, 0) == 0 && !labelled &&
                             labelled.error().rfind(expected, 0) == 0;
    return as_expected ? 0 : 1;
}
