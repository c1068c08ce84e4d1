// SPDX-License-Identifier: Apache-2.0
// lint/config.h: biimaps.toml parsing, its located findings, the walk up
// and the per-path overrides.
#include "lint/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace biimaps::lint {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::optional<Config> Parse(std::string_view text, DiagnosticList& list) {
  return ParseConfig(text, "proj/biimaps.toml", list);
}

TEST(ConfigTest, ReadsEverySetting) {
  DiagnosticList list;
  std::optional<Config> config = Parse(R"(
disable = ["BIM402", "unused-definition"]
werror = true
deep-budget = 5000
deep = false
exclude = ["generated"]

[[override]]
files = ["legacy/*"]
disable = ["BIM201"]
werror = false
)",
                                       list);
  ASSERT_TRUE(config.has_value());
  EXPECT_TRUE(list.items().empty());
  EXPECT_EQ(config->dir, "proj");
  EXPECT_EQ(config->settings.disable.size(), 2u);
  EXPECT_EQ(config->settings.disable[0], Code{402});
  EXPECT_EQ(config->settings.werror, true);
  EXPECT_EQ(config->settings.deep_budget, 5000u);
  EXPECT_EQ(config->settings.deep, false);
  EXPECT_EQ(config->exclude, std::vector<std::string>{"generated"});
  ASSERT_EQ(config->overrides.size(), 1u);
  EXPECT_EQ(config->overrides[0].files, std::vector<std::string>{"legacy/*"});
  EXPECT_EQ(config->overrides[0].settings.werror, false);
}

TEST(ConfigTest, SyntaxErrorIsLocated) {
  DiagnosticList list;
  EXPECT_FALSE(Parse("werror = true\ndisable = [\"BIM402\"\n", list));
  ASSERT_EQ(list.items().size(), 1u);
  const Diagnostic& d = list.items()[0];
  EXPECT_EQ(d.code, Code::kConfigSyntax);
  EXPECT_EQ(d.file, "proj/biimaps.toml");
  EXPECT_GE(d.loc.line, 2u);
}

TEST(ConfigTest, EveryBadKeyAndValueInOnePass) {
  DiagnosticList list;
  EXPECT_FALSE(Parse(R"(disabel = ["BIM402"]
werror = "yes"
deep-budget = 0
disable = ["BIM999", 3]

[[override]]
werrr = true
)",
                     list));
  std::vector<Diagnostic> d = list.Take();
  ASSERT_EQ(d.size(), 7u);
  EXPECT_EQ(d[0].code, Code::kConfigUnknownKey);
  EXPECT_EQ(d[0].loc.line, 1u);
  EXPECT_EQ(d[0].loc.column, 1u);
  EXPECT_THAT(d[0].message, HasSubstr("did you mean 'disable'?"));
  EXPECT_EQ(d[1].code, Code::kConfigBadValue);
  EXPECT_EQ(d[1].loc.line, 2u);
  EXPECT_EQ(d[1].loc.column, 10u);
  EXPECT_EQ(d[2].code, Code::kConfigBadValue);
  EXPECT_EQ(d[2].loc.line, 3u);
  EXPECT_THAT(d[3].message, HasSubstr("'BIM999' is no diagnostic code"));
  EXPECT_EQ(d[3].loc.column, 12u);
  EXPECT_EQ(d[4].code, Code::kConfigBadValue);  // the 3
  // In the file's order: the [[override]] header (no files) before its key.
  EXPECT_EQ(d[5].code, Code::kConfigBadValue);
  EXPECT_THAT(d[5].message, HasSubstr("needs 'files'"));
  EXPECT_EQ(d[6].code, Code::kConfigUnknownKey);
  EXPECT_THAT(d[6].message, HasSubstr("in [[override]]"));
  EXPECT_THAT(d[6].message, HasSubstr("did you mean 'werror'?"));
}

TEST(ConfigTest, OverridesApplyInOrderAndDisableListsAddUp) {
  DiagnosticList list;
  std::optional<Config> config = Parse(R"(
disable = ["BIM402"]
deep-budget = 100

[[override]]
files = ["legacy"]
disable = ["BIM201"]
deep-budget = 200

[[override]]
files = ["legacy/old.xml"]
deep-budget = 300
)",
                                       list);
  ASSERT_TRUE(config.has_value());
  ConfigSettings top = SettingsFor(*config, "proj/new.xml");
  EXPECT_EQ(top.disable.size(), 1u);
  EXPECT_EQ(top.deep_budget, 100u);
  ConfigSettings legacy = SettingsFor(*config, "proj/legacy/a.xml");
  EXPECT_EQ(legacy.disable.size(), 2u);
  EXPECT_EQ(legacy.deep_budget, 200u);
  EXPECT_EQ(SettingsFor(*config, "proj/legacy/old.xml").deep_budget, 300u);
  // Paths are compared from the configuration's directory, however named.
  EXPECT_EQ(SettingsFor(*config, "proj/./x/../legacy/old.xml").deep_budget,
            300u);
}

TEST(ConfigTest, FindConfigWalksUpToTheNearest) {
  const fs::path root = fs::temp_directory_path() /
                        ("biimaps_config_test_" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "a" / "b" / "c");
  std::ofstream(root / "biimaps.toml") << "werror = true\n";
  std::ofstream(root / "a" / "b" / "biimaps.toml") << "werror = false\n";
  EXPECT_EQ(FindConfig((root / "a" / "b" / "c").string()),
            (root / "a" / "b" / "biimaps.toml").string());
  EXPECT_EQ(FindConfig((root / "a").string()),
            (root / "biimaps.toml").string());
  fs::remove(root / "biimaps.toml");
  // Nothing above: only a stray one in the file system's root would count.
  if (!fs::exists("/biimaps.toml")) {
    EXPECT_EQ(FindConfig((root / "a").string()), std::nullopt);
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace biimaps::lint
