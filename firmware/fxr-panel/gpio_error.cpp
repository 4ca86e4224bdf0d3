#include <cerrno>
#include <cstring>

#include "gpio_lines.hpp"

namespace fxr::panel {

std::string gpio_error(const std::string& what, int error_number) {
    std::string text = what + ": " + std::strerror(error_number);
    if (error_number == ENOENT) text += " (is this the board's GPIO chip? see gpiodetect)";
    if (error_number == EACCES || error_number == EPERM) text += " (add the user to the gpio group, or run as root)";
    if (error_number == EBUSY) text += " (another program or a kernel driver holds the line)";
    return text;
}

}  // namespace fxr::panel
