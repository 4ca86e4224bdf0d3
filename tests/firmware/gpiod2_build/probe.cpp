// Links the libgpiod 2.x GpioLines and runs them against a missing chip: prints the API and the
// error, exits 0 when both are as expected.
#include <cstdio>
#include <string>

#include "gpio_lines.hpp"

int main() {
    std::unique_ptr<fxr::panel::GpioLines> lines;
    const fxr::panel::Problem problem = fxr::panel::GpioLines::open("/dev/gpiochip-fxr-missing", {25, 27, 24}, lines);
    std::printf("%s: %s\n", fxr::panel::GpioLines::api(), problem ? problem->c_str() : "opened");
    const bool as_expected = std::string(fxr::panel::GpioLines::api()) == "libgpiod 2.x" && problem &&
                             problem->rfind("cannot open GPIO chip /dev/gpiochip-fxr-missing: No such file", 0) == 0;
    return as_expected ? 0 : 1;
}
