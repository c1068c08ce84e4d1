// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/study_parts.h"

#include <fmt/format.h>

#include <charconv>
#include <map>

namespace biimaps::executor::sim {
namespace {

// Every refusal of a set of parts.
Status BadParts(std::string message) {
  return {StatusCode::kBadFormat, std::move(message)};
}

constexpr std::string_view kStudyPartPrefix = "# biimaps study part ";

template <typename T>
bool Take(std::string_view& text, T& value) {
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || p == text.data()) return false;
  text.remove_prefix(static_cast<size_t>(p - text.data()));
  return true;
}

bool TakeHex(std::string_view& text, uint64_t& value) {
  if (text.size() != 16) return false;
  auto [p, ec] =
      std::from_chars(text.data(), text.data() + text.size(), value, 16);
  if (ec != std::errc() || p != text.data() + text.size()) return false;
  text.remove_prefix(text.size());
  return true;
}

bool Literal(std::string_view& text, std::string_view literal) {
  if (text.substr(0, literal.size()) != literal) return false;
  text.remove_prefix(literal.size());
  return true;
}

std::string EscapeLabel(std::string_view label) {
  std::string out;
  for (char c : label) {
    if (c == '%') {
      out += "%25";
    } else if (c == '\n') {
      out += "%0A";
    } else if (c == '\r') {
      out += "%0D";
    } else {
      out += c;
    }
  }
  return out;
}

std::string UnescapeLabel(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const std::string_view code = text.substr(i, 3);
    if (code == "%25" || code == "%0A" || code == "%0D") {
      out += code == "%25" ? '%' : code == "%0A" ? '\n' : '\r';
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string Exact(std::optional<double> value) {
  return value ? fmt::format("{}", *value) : std::string();
}

// A whole field as a number (an empty one as nullopt when `optional`).
template <typename T>
bool Field(std::string_view field, T& value) {
  return Take(field, value) && field.empty();
}
bool OptionalField(std::string_view field, std::optional<double>& value) {
  if (field.empty()) return true;
  double v = 0;
  if (!Field(field, v)) return false;
  value = v;
  return true;
}

std::optional<SweepRow> ParseExactRow(std::string_view line) {
  std::vector<std::string_view> f;
  for (size_t comma; (comma = line.find(',')) != std::string_view::npos;) {
    f.push_back(line.substr(0, comma));
    line.remove_prefix(comma + 1);
  }
  f.push_back(line);
  SweepRow row;
  int timed_out = 0;
  const std::optional<System> system =
      f.size() == 12 ? ParseSystem(f[0]) : std::nullopt;
  if (!system || !Field(f[1], row.vehicles) || !Field(f[2], row.comm) ||
      !Field(f[3], row.trial) || !Field(f[4], row.seed) ||
      !Field(f[5], row.run.time_s) || !Field(f[6], timed_out) ||
      timed_out < 0 || timed_out > 1 || !OptionalField(f[7], row.scores.t) ||
      !Field(f[8], row.scores.r) || !Field(f[9], row.scores.m) ||
      !Field(f[10], row.scores.x) ||
      !OptionalField(f[11], row.scores.efficiency)) {
    return std::nullopt;
  }
  row.system = *system;
  row.run.timed_out = timed_out == 1;
  return row;
}

// The next line of `body` (without '\n'), or nullopt at the end or on a
// last line without '\n' (*cut set).
std::optional<std::string_view> NextLine(std::string_view& body, bool* cut) {
  const size_t end = body.find('\n');
  if (end == std::string_view::npos) {
    *cut = !body.empty();
    return std::nullopt;
  }
  const std::string_view line = body.substr(0, end);
  body.remove_prefix(end + 1);
  return line;
}

// Part `part`'s plans into `result`: exactly last - first plans of `rows`
// rows each, and nothing after them.
Status ReadPlans(const SweepPart& part, const StudyPartHeader& h,
                 std::string_view body, StudyResult& result) {
  const std::string where =
      fmt::format("{}: shard {}/{}", part.name, h.shard.index, h.shard.count);
  const size_t want = h.last - h.first;
  bool cut = false;
  for (size_t p = 0; p < want; ++p) {
    const auto line = NextLine(body, &cut);
    if (!line || line->substr(0, 5) != "plan ") {
      return BadParts(fmt::format("{} is truncated: {} of {} plans{}", where, p,
                                  want, line ? ", then not a plan line" : ""));
    }
    result.labels.push_back(UnescapeLabel(line->substr(5)));
    result.rows.emplace_back();
    for (size_t r = 0; r < h.rows; ++r) {
      const auto row_line = NextLine(body, &cut);
      const auto row = row_line ? ParseExactRow(*row_line) : std::nullopt;
      if (row_line && !row) {
        return BadParts(
            fmt::format("{}: plan {} ('{}'), row {} is not a study row: "
                        "'{}'",
                        where, h.first + p, result.labels.back(), r + 1,
                        row_line->substr(0, 80)));
      }
      if (!row) {
        return BadParts(
            fmt::format("{} is truncated: plan {} ('{}') has {} of {} rows{}",
                        where, h.first + p, result.labels.back(), r, h.rows,
                        cut ? ", then a cut row" : ""));
      }
      result.rows.back().push_back(*row);
    }
  }
  if (!body.empty()) {
    return BadParts(where + " has more than its " + std::to_string(want) +
                    " plans");
  }
  return {};
}

StatusOr<StudyPartHeader> HeaderOf(const SweepPart& part) {
  const size_t end = part.bytes.find('\n');
  const auto h =
      end == std::string::npos
          ? std::nullopt
          : ParseStudyPartLine(std::string_view(part.bytes).substr(0, end));
  if (!h) {
    return BadParts(part.name + ":1: not a study part (it should start with '" +
                    std::string(kStudyPartPrefix) +
                    "I/N ...', as `biimaps study --shard I/N` writes it)");
  }
  if (ShardRows(h->plans, h->shard) != std::pair{h->first, h->last}) {
    return BadParts(fmt::format(
        "{}:1: shard {}/{} cannot hold plans {}-{} of {}", part.name,
        h->shard.index, h->shard.count, h->first, h->last, h->plans));
  }
  return *h;
}

bool SameStudy(const StudyPartHeader& a, const StudyPartHeader& b) {
  return a.grid == b.grid && a.shard.count == b.shard.count &&
         a.plans == b.plans && a.rows == b.rows && a.trials == b.trials;
}

using ShardEntry = std::pair<const SweepPart*, StudyPartHeader>;

// "shards 1/4 (plans 5-10 of 20), 3/4 (plans 15-20 of 20) are missing".
std::string MissingShards(const std::map<uint32_t, ShardEntry>& by_shard,
                          const StudyPartHeader& study) {
  std::string missing;
  size_t count = 0;
  for (uint32_t i = 0; i < study.shard.count; ++i) {
    if (by_shard.count(i) != 0) continue;
    const auto [a, b] = ShardRows(study.plans, {i, study.shard.count});
    missing += fmt::format("{}{}/{} (plans {}-{} of {})", count ? ", " : "", i,
                           study.shard.count, a, b, study.plans);
    ++count;
  }
  return fmt::format("{} {} {} missing", count == 1 ? "shard" : "shards",
                     missing, count == 1 ? "is" : "are");
}

}  // namespace

std::string StudyPartLine(const StudyPartHeader& h) {
  return fmt::format(
      "{}{}/{} plans {}-{} of {} rows {} trials {} grid {:016x}\n",
      kStudyPartPrefix, h.shard.index, h.shard.count, h.first, h.last, h.plans,
      h.rows, h.trials, h.grid);
}

std::optional<StudyPartHeader> ParseStudyPartLine(std::string_view line) {
  StudyPartHeader h;
  if (!Literal(line, kStudyPartPrefix) || !Take(line, h.shard.index) ||
      !Literal(line, "/") || !Take(line, h.shard.count) ||
      !Literal(line, " plans ") || !Take(line, h.first) ||
      !Literal(line, "-") || !Take(line, h.last) || !Literal(line, " of ") ||
      !Take(line, h.plans) || !Literal(line, " rows ") || !Take(line, h.rows) ||
      !Literal(line, " trials ") || !Take(line, h.trials) ||
      !Literal(line, " grid ") || !TakeHex(line, h.grid) ||
      h.shard.count == 0 || h.shard.index >= h.shard.count) {
    return std::nullopt;
  }
  return h;
}

std::string StudyPartText(const StudyPartHeader& header,
                          const StudyResult& result) {
  std::string text = StudyPartLine(header);
  for (size_t p = 0; p < result.rows.size(); ++p) {
    text += "plan " + EscapeLabel(result.labels[p]) + '\n';
    for (const SweepRow& r : result.rows[p]) {
      text += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n",
                          SystemName(r.system), r.vehicles, r.comm, r.trial,
                          r.seed, r.run.time_s, r.run.timed_out ? 1 : 0,
                          Exact(r.scores.t), r.scores.r, r.scores.m, r.scores.x,
                          Exact(r.scores.efficiency));
    }
  }
  return text;
}

StatusOr<StudyResult> MergeStudyParts(const std::vector<SweepPart>& parts,
                                      uint32_t* trials) {
  if (parts.empty()) {
    return BadParts("no parts to merge");
  }
  std::map<uint32_t, ShardEntry> by_shard;
  for (const SweepPart& part : parts) {
    const StatusOr<StudyPartHeader> h = HeaderOf(part);
    if (!h.ok()) return h.status();
    const auto [first, study] =
        by_shard.empty() ? ShardEntry{&part, *h} : by_shard.begin()->second;
    if (!SameStudy(*h, study)) {
      return BadParts(fmt::format(
          "{}: shard {}/{} is of another study than {} ({} shards of {} plans "
          "x {} rows, grid {:016x}; here {} shards of {} plans x {} rows, "
          "grid {:016x}): different plans, grid, seed or world",
          part.name, h->shard.index, h->shard.count, first->name,
          study.shard.count, study.plans, study.rows, study.grid,
          h->shard.count, h->plans, h->rows, h->grid));
    }
    auto [it, added] = by_shard.try_emplace(h->shard.index, &part, *h);
    if (!added) {
      return BadParts(fmt::format("shard {}/{} is given twice: {} and {}",
                                  h->shard.index, h->shard.count,
                                  it->second.first->name, part.name));
    }
  }
  const StudyPartHeader study = by_shard.begin()->second.second;
  if (by_shard.size() != study.shard.count) {
    return BadParts(MissingShards(by_shard, study));
  }
  StudyResult result;
  for (const auto& [index, entry] : by_shard) {
    const auto& [part, h] = entry;
    const std::string_view body =
        std::string_view(part->bytes).substr(part->bytes.find('\n') + 1);
    if (Status read = ReadPlans(*part, h, body, result); !read.ok()) {
      return read;
    }
  }
  *trials = study.trials;
  return result;
}

}  // namespace biimaps::executor::sim
