// SPDX-License-Identifier: Apache-2.0
#include "lint/config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "compiler/plan_files.h"
#include "compiler/spelling.h"

namespace biimaps::lint {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kTopKeys[] = {"disable", "werror",  "deep-budget",
                                         "deep",    "exclude", "override"};
constexpr std::string_view kOverrideKeys[] = {"files", "disable", "werror",
                                              "deep-budget", "deep"};

SourceLoc LocOf(const toml::source_region& region) {
  return {static_cast<uint32_t>(region.begin.line),
          static_cast<uint32_t>(region.begin.column)};
}

// Reads the tables of one file, reporting as it goes; ok() is false once
// anything was reported.
class ConfigReader {
 public:
  ConfigReader(std::string path, DiagnosticSink& sink)
      : path_(std::move(path)), sink_(sink) {}

  [[nodiscard]] bool ok() const { return found_.empty(); }

  // toml++ keeps a table's keys sorted, not in the file's order: the
  // findings go out sorted by place, as every other phase reports them.
  void Flush() {
    std::stable_sort(found_.begin(), found_.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                       return std::pair(a.loc.line, a.loc.column) <
                              std::pair(b.loc.line, b.loc.column);
                     });
    for (Diagnostic& d : found_) sink_.Report(std::move(d));
    found_.clear();
  }

  void UnknownKey(const toml::key& key, std::span<const std::string_view> known,
                  std::string_view where) {
    ClosestName closest(key.str());
    for (std::string_view name : known) closest.Consider(name);
    const std::string hint = closest.DidYouMean();
    Report(MakeDiagnostic<Code::kConfigUnknownKey>(
        path_, LocOf(key.source()), key.str(), where,
        hint.empty() ? "" : "; " + hint));
  }

  void BadValue(const toml::node& node, std::string message) {
    Report(MakeDiagnostic<Code::kConfigBadValue>(path_, LocOf(node.source()),
                                                 std::move(message)));
  }

  // A setting key (disable, werror, deep-budget, deep) of a table into `out`;
  // false when `key` is not one.
  bool Setting(std::string_view key, const toml::node& node,
               ConfigSettings& out) {
    if (key == "disable") {
      Codes(node, out.disable);
    } else if (key == "werror") {
      out.werror = Bool(node, key);
    } else if (key == "deep") {
      out.deep = Bool(node, key);
    } else if (key == "deep-budget") {
      const toml::value<int64_t>* n = node.as_integer();
      if (n == nullptr || n->get() < 1) {
        BadValue(node, "'deep-budget' is a whole number of states, at least 1");
      } else {
        out.deep_budget = static_cast<uint64_t>(n->get());
      }
    } else {
      return false;
    }
    return true;
  }

  std::vector<std::string> Strings(const toml::node& node,
                                   std::string_view key) {
    std::vector<std::string> out;
    const toml::array* array = node.as_array();
    if (array == nullptr) {
      BadValue(node, fmt::format("'{}' is an array of strings", key));
      return out;
    }
    for (const toml::node& item : *array) {
      if (const toml::value<std::string>* s = item.as_string()) {
        out.push_back(s->get());
      } else {
        BadValue(item, fmt::format("'{}' is an array of strings", key));
      }
    }
    return out;
  }

  void ReadOverride(const toml::node& node, Config& config) {
    const toml::table* table = node.as_table();
    if (table == nullptr) {
      BadValue(node, "'override' is an array of tables ([[override]])");
      return;
    }
    ConfigOverride entry;
    bool has_files = false;
    for (auto&& [key, value] : *table) {
      if (key.str() == "files") {
        entry.files = Strings(value, "files");
        has_files = true;
      } else if (!Setting(key.str(), value, entry.settings)) {
        UnknownKey(key, kOverrideKeys, " in [[override]]");
      }
    }
    if (!has_files || entry.files.empty()) {
      BadValue(node, "an [[override]] needs 'files', the globs it applies to");
    }
    config.overrides.push_back(std::move(entry));
  }

 private:
  void Report(Diagnostic d) { found_.push_back(std::move(d)); }

  std::optional<bool> Bool(const toml::node& node, std::string_view key) {
    if (const toml::value<bool>* b = node.as_boolean()) return b->get();
    BadValue(node, fmt::format("'{}' is true or false", key));
    return std::nullopt;
  }

  void Codes(const toml::node& node, std::vector<Code>& out) {
    const toml::array* array = node.as_array();
    if (array == nullptr) {
      BadValue(node,
               "'disable' is an array of codes or slugs, e.g. "
               "[\"BIM402\", \"unused-definition\"]");
      return;
    }
    for (const toml::node& item : *array) {
      const toml::value<std::string>* s = item.as_string();
      std::optional<Code> code = s ? ParseCode(s->get()) : std::nullopt;
      if (code) {
        out.push_back(*code);
        continue;
      }
      BadValue(item, s ? fmt::format("'{}' is no diagnostic code or slug "
                                     "(`biimaps rules` lists them)",
                                     s->get())
                       : std::string("'disable' holds codes or slugs, as "
                                     "strings"));
    }
  }

  std::string path_;
  DiagnosticSink& sink_;
  std::vector<Diagnostic> found_;
};

void Overlay(const ConfigSettings& over, ConfigSettings& out) {
  out.disable.insert(out.disable.end(), over.disable.begin(),
                     over.disable.end());
  if (over.werror) out.werror = over.werror;
  if (over.deep_budget) out.deep_budget = over.deep_budget;
  if (over.deep) out.deep = over.deep;
}

}  // namespace

std::optional<Config> ParseConfig(std::string_view text,
                                  const std::string& path,
                                  DiagnosticSink& sink) {
  toml::table table;
  try {
    table = toml::parse(text, path);
  } catch (const toml::parse_error& error) {
    sink.Report(MakeDiagnostic<Code::kConfigSyntax>(
        path, LocOf(error.source()), std::string(error.description())));
    return std::nullopt;
  }
  Config config;
  config.path = path;
  config.dir = fs::path(path).parent_path().lexically_normal().string();
  ConfigReader reader(path, sink);
  for (auto&& [key, value] : table) {
    if (reader.Setting(key.str(), value, config.settings)) continue;
    if (key.str() == "exclude") {
      config.exclude = reader.Strings(value, "exclude");
    } else if (key.str() == "override") {
      if (const toml::array* list = value.as_array()) {
        for (const toml::node& entry : *list)
          reader.ReadOverride(entry, config);
      } else {
        reader.BadValue(value,
                        "'override' is an array of tables "
                        "([[override]])");
      }
    } else {
      reader.UnknownKey(key, kTopKeys, "");
    }
  }
  if (!reader.ok()) {
    reader.Flush();
    return std::nullopt;
  }
  return config;
}

std::optional<std::string> FindConfig(const std::string& dir) {
  std::error_code ec;
  fs::path at = fs::absolute(dir.empty() ? "." : dir, ec).lexically_normal();
  if (ec) return std::nullopt;
  while (true) {
    fs::path candidate = at / kConfigFileName;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    if (!at.has_relative_path()) return std::nullopt;  // the root
    at = at.parent_path();
  }
}

ConfigSettings SettingsFor(const Config& config, const std::string& plan_path) {
  ConfigSettings out = config.settings;
  std::error_code ec;
  const fs::path plan = fs::absolute(plan_path, ec).lexically_normal();
  const fs::path dir = fs::absolute(config.dir.empty() ? "." : config.dir, ec)
                           .lexically_normal();
  const std::string relative = plan.lexically_relative(dir).generic_string();
  for (const ConfigOverride& entry : config.overrides) {
    if (ExcludedPath(relative, entry.files)) Overlay(entry.settings, out);
  }
  return out;
}

}  // namespace biimaps::lint
