// What the real transport can show without hardware: a missing device, a missing permission, a
// file that is not a spidev device, a missing GPIO chip, and bufsiz from sysfs.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "gpio_lines.hpp"
#include "spidev_transport.hpp"

namespace fxr::panel {
namespace {

std::string temp_file(const char* content) {
    char path[] = "/tmp/fxr_spidevXXXXXX";
    const int fd = mkstemp(path);
    EXPECT_GE(fd, 0);
    close(fd);
    std::ofstream(path) << content;
    return path;
}

TEST(Spidev, MissingDeviceNamesItAndHintsAtSpiOn) {
    UniqueFd fd;
    const host::Result<> p = open_spidev("/dev/spidev9.9", 32'000'000, 0, fd);
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error(),
              "cannot open /dev/spidev9.9: No such file or directory (is SPI enabled? dtparam=spi=on in "
              "config.txt, then reboot)");
    EXPECT_FALSE(fd);
}

TEST(Spidev, ARegularFileIsNotASpidevDevice) {
    const std::string path = temp_file("x");
    UniqueFd fd;
    const host::Result<> p = open_spidev(path, 32'000'000, 0, fd);
    std::remove(path.c_str());
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error(), "cannot set SPI mode on " + path + ": Inappropriate ioctl for device (not a spidev device)");
    EXPECT_FALSE(fd);
}

// EACCES as an unprivileged user: as root the check runs in a child that drops to nobody.
TEST(Spidev, MissingPermissionSaysSo) {
    const std::string path = temp_file("x");
    ASSERT_EQ(chmod(path.c_str(), 0600), 0);
    const std::string expected = "cannot open " + path +
                                 ": Permission denied (add the user to the spi group, or run as root)";
    if (geteuid() != 0) {
        ASSERT_EQ(chmod(path.c_str(), 0000), 0);
        UniqueFd fd;
        EXPECT_EQ(open_spidev(path, 32'000'000, 0, fd).error(), expected);
    } else {
        const pid_t child = fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            if (setgid(65534) != 0 || setuid(65534) != 0) _exit(3);
            UniqueFd fd;
            _exit(open_spidev(path, 32'000'000, 0, fd).error() == expected ? 0 : 1);
        }
        int status = 0;
        ASSERT_EQ(waitpid(child, &status, 0), child);
        EXPECT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 0) << "1: another message, 3: cannot drop to nobody";
    }
    std::remove(path.c_str());
}

TEST(Spidev, TransportOpenFailsBeforeTouchingTheLines) {
    std::unique_ptr<SpidevTransport> transport;
    const host::Result<> p = SpidevTransport::open({"/dev/spidev9.9", 32'000'000, 0, {}, {25, 27, 24}}, transport);
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().rfind("cannot open /dev/spidev9.9: ", 0), 0u);
    EXPECT_EQ(transport, nullptr);
}

TEST(Spidev, BufsizFromSysfsOrTheDefault) {
    const std::string path = temp_file("8192\n");
    EXPECT_EQ(read_spidev_bufsiz(path.c_str()), 8192u);
    std::remove(path.c_str());
    EXPECT_EQ(read_spidev_bufsiz("/nonexistent/bufsiz"), 4096u);
}

TEST(GpioLines, MissingChipNamesIt) {
    std::unique_ptr<GpioLines> lines;
    const host::Result<> p = GpioLines::open("/dev/gpiochip-fxr-missing", {25, 27, 24}, lines);
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().rfind("cannot open GPIO chip /dev/gpiochip-fxr-missing: No such file or directory", 0), 0u)
        << p.error();
    EXPECT_EQ(lines, nullptr);
    std::string label;
    const host::Result<> labelled = GpioLines::read_label("/dev/gpiochip-fxr-missing", label);
    ASSERT_FALSE(labelled);
    EXPECT_EQ(labelled.error().rfind("cannot open GPIO chip /dev/gpiochip-fxr-missing: No such file", 0), 0u)
        << labelled.error();
}

}  // namespace
}  // namespace fxr::panel
