// Finding the header's GPIO chip by its label, on the chip lists of real boards (gpiodetect's
// output), and listing the chips of a directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "gpio_chip.hpp"

namespace fxr::panel {
namespace {

// A Raspberry Pi 5 with a kernel before 6.6.45.
const std::vector<FoundChip> kPi5OldKernel = {{"/dev/gpiochip0", "gpio-brcmstb@107d508500", ""},
                                              {"/dev/gpiochip1", "gpio-brcmstb@107d508520", ""},
                                              {"/dev/gpiochip2", "gpio-brcmstb@107d517c00", ""},
                                              {"/dev/gpiochip3", "gpio-brcmstb@107d517c20", ""},
                                              {"/dev/gpiochip4", "pinctrl-rp1", ""}};
// A Raspberry Pi 4.
const std::vector<FoundChip> kPi4 = {{"/dev/gpiochip0", "pinctrl-bcm2711", ""},
                                     {"/dev/gpiochip1", "raspberrypi-exp-gpio", ""}};

TEST(GpioChip, FoundByItsLabelOnEveryPi) {
    std::string path;
    ASSERT_TRUE(choose_gpio_chip(kPi5OldKernel, {}, path));
    EXPECT_EQ(path, "/dev/gpiochip4");
    ASSERT_TRUE(choose_gpio_chip(kPi4, {}, path));
    EXPECT_EQ(path, "/dev/gpiochip0");
}

TEST(GpioChip, NamedChipWithAnotherLabelIsRefusedNamingBoth) {
    std::string path = "unchanged";
    const host::Result<> p = choose_gpio_chip(kPi5OldKernel, {"/dev/gpiochip0"}, path);
    ASSERT_FALSE(p);
    EXPECT_NE(p.error().find("/dev/gpiochip0 is 'gpio-brcmstb@107d508500', not the header's chip 'pinctrl-*'"),
              std::string::npos)
        << p.error();
    EXPECT_NE(p.error().find("/dev/gpiochip4 'pinctrl-rp1'"), std::string::npos) << p.error();
    EXPECT_EQ(path, "unchanged");
    // The same chip passes with its own label, or with none checked; the header's chip as it is.
    ASSERT_TRUE(choose_gpio_chip(kPi5OldKernel, {"/dev/gpiochip0", "gpio-brcmstb@*"}, path));
    EXPECT_EQ(path, "/dev/gpiochip0");
    ASSERT_TRUE(choose_gpio_chip(kPi5OldKernel, {"/dev/gpiochip1", "any"}, path));
    EXPECT_EQ(path, "/dev/gpiochip1");
    ASSERT_TRUE(choose_gpio_chip(kPi5OldKernel, {"/dev/gpiochip4"}, path));
    EXPECT_EQ(path, "/dev/gpiochip4");
}

TEST(GpioChip, NoneOrSeveralMatchingSaySo) {
    std::string path;
    const std::vector<FoundChip> other_board = {{"/dev/gpiochip0", "gpio0", ""}, {"/dev/gpiochip1", "gpio1", ""}};
    const host::Result<> none = choose_gpio_chip(other_board, {}, path);
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().find(
                  "no GPIO chip is labelled 'pinctrl-*' (chips: /dev/gpiochip0 'gpio0', /dev/gpiochip1 'gpio1')"),
              std::string::npos)
        << none.error();
    const host::Result<> several = choose_gpio_chip(other_board, {std::nullopt, "gpio*"}, path);
    ASSERT_FALSE(several);
    EXPECT_NE(several.error().find("several GPIO chips are labelled 'gpio*' (/dev/gpiochip0, /dev/gpiochip1)"),
              std::string::npos)
        << several.error();
    ASSERT_TRUE(choose_gpio_chip(other_board, {std::nullopt, "gpio1"}, path));
    EXPECT_EQ(path, "/dev/gpiochip1");
    EXPECT_FALSE(choose_gpio_chip({}, {}, path));  // no chips at all
}

TEST(GpioChip, UnreadableOrAbsentNamedChipIsLeftToTheOpen) {
    std::string path;
    const std::vector<FoundChip> unreadable = {{"/dev/gpiochip0", std::nullopt, "Permission denied"}};
    ASSERT_TRUE(choose_gpio_chip(unreadable, {"/dev/gpiochip0"}, path));
    EXPECT_EQ(path, "/dev/gpiochip0");
    ASSERT_TRUE(choose_gpio_chip(unreadable, {"/dev/gpiochip7"}, path));
    EXPECT_EQ(path, "/dev/gpiochip7");
    const host::Result<> p = choose_gpio_chip(unreadable, {}, path);
    ASSERT_FALSE(p);
    EXPECT_NE(p.error().find("/dev/gpiochip0 (Permission denied)"), std::string::npos) << p.error();
}

TEST(GpioChip, ListsGpiochipEntriesInNumberOrder) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("fxr_gpio_chips_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    for (const char* name : {"gpiochip10", "gpiochip2", "gpiochipX", "spidev0.0", "gpiochip0"})
        std::ofstream(dir / name) << "";
    const auto chips = list_gpio_chips(dir.string(), [](const std::string& path, std::string& label) -> host::Result<> {
        if (path.ends_with("gpiochip2")) return host::fail("cannot open GPIO chip " + path + ": Permission denied");
        label = "label of " + std::filesystem::path(path).filename().string();
        return {};
    });
    std::filesystem::remove_all(dir);
    ASSERT_EQ(chips.size(), 3u);
    EXPECT_EQ(chips[0].path, (dir / "gpiochip0").string());
    EXPECT_EQ(chips[0].label, "label of gpiochip0");
    EXPECT_EQ(chips[1].path, (dir / "gpiochip2").string());
    EXPECT_EQ(chips[1].label, std::nullopt);
    EXPECT_NE(chips[1].error.find("Permission denied"), std::string::npos);
    EXPECT_EQ(chips[2].label, "label of gpiochip10");
}

}  // namespace
}  // namespace fxr::panel
