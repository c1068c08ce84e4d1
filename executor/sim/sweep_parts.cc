// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/sweep_parts.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>

namespace biimaps::executor::sim {

uint64_t Fingerprint(std::string_view bytes) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

namespace {

constexpr std::string_view kPartPrefix = "# biimaps sweep part ";

// Reads an unsigned number at the front of `text` and drops it.
template <typename T>
bool TakeNumber(std::string_view& text, T& value, int base = 10) {
  auto [p, ec] =
      std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (ec != std::errc() || p == text.data()) return false;
  text.remove_prefix(static_cast<size_t>(p - text.data()));
  return true;
}

bool TakeLiteral(std::string_view& text, std::string_view literal) {
  if (text.substr(0, literal.size()) != literal) return false;
  text.remove_prefix(literal.size());
  return true;
}

// Every refusal of a set of parts.
Status BadParts(std::string message) {
  return {StatusCode::kBadFormat, std::move(message)};
}

std::string ShardName(const PartHeader& h) {
  return fmt::format("shard {}/{}", h.shard.index, h.shard.count);
}

// The rows of a part after its line: the header (shard 0 only), then
// exactly last - first complete rows of the CSV's field count.
Status CheckBody(const SweepPart& part, const PartHeader& h,
                 std::string_view body) {
  const std::string where = part.name + ": " + ShardName(h);
  if (h.shard.index == 0) {
    const std::string header = std::string(kSweepCsvHeader) + '\n';
    if (body.substr(0, header.size()) != header) {
      return BadParts(where + " does not start with the CSV header");
    }
    body.remove_prefix(header.size());
  }
  const size_t want = h.last - h.first;
  const auto fields = std::count(kSweepCsvHeader.begin(), kSweepCsvHeader.end(),
                                 ',');  // commas per row
  size_t rows = 0;
  while (!body.empty()) {
    const size_t end = body.find('\n');
    if (end == std::string_view::npos) {
      return BadParts(fmt::format(
          "{} is truncated: {} of {} rows, then a cut row", where, rows, want));
    }
    const std::string_view row = body.substr(0, end);
    if (row == kSweepCsvHeader) {
      return BadParts(fmt::format("{}: the CSV header where row {} belongs",
                                  where, rows + 1));
    }
    if (std::count(row.begin(), row.end(), ',') != fields) {
      return BadParts(fmt::format("{}: row {} is not a sweep row: '{}'", where,
                                  rows + 1, row.substr(0, 80)));
    }
    ++rows;
    body.remove_prefix(end + 1);
  }
  if (rows != want) {
    return BadParts(
        rows < want
            ? fmt::format("{} is truncated: {} of {} rows", where, rows, want)
            : fmt::format("{} has too many rows: {}, not {}", where, rows,
                          want));
  }
  return {};
}

// A part's header, checked against its own shard arithmetic.
StatusOr<PartHeader> HeaderOf(const SweepPart& part) {
  const size_t end = part.bytes.find('\n');
  const std::optional<PartHeader> h = ParsePartLine(
      std::string_view(part.bytes)
          .substr(0, end == std::string::npos ? part.bytes.size() : end));
  if (!h || end == std::string::npos) {
    return BadParts(part.name + ":1: not a sweep part (it should start with '" +
                    std::string(kPartPrefix) +
                    "I/N ...', as `biimaps sweep "
                    "--shard I/N` writes it)");
  }
  if (ShardRows(h->rows, h->shard) != std::pair{h->first, h->last}) {
    return BadParts(fmt::format("{}:1: {} cannot hold rows {}-{} of {}",
                                part.name, ShardName(*h), h->first, h->last,
                                h->rows));
  }
  return *h;
}

// "shards 1/4 (rows 6-12 of 24), 3/4 (rows 18-24 of 24) are missing".
template <typename Map>
std::string MissingShards(const Map& by_shard, const PartHeader& sweep) {
  std::string list;
  size_t missing = 0;
  for (uint32_t i = 0; i < sweep.shard.count; ++i) {
    if (by_shard.count(i) != 0) continue;
    const auto [a, b] = ShardRows(sweep.rows, {i, sweep.shard.count});
    list += fmt::format("{}{}/{} (rows {}-{} of {})", missing ? ", " : "", i,
                        sweep.shard.count, a, b, sweep.rows);
    ++missing;
  }
  return fmt::format("{} {} {} missing", missing == 1 ? "shard" : "shards",
                     list, missing == 1 ? "is" : "are");
}

}  // namespace

std::string PartLine(const PartHeader& h) {
  return fmt::format("{}{}/{} rows {}-{} of {} grid {:016x}\n", kPartPrefix,
                     h.shard.index, h.shard.count, h.first, h.last, h.rows,
                     h.grid);
}

std::optional<PartHeader> ParsePartLine(std::string_view line) {
  PartHeader h;
  if (!TakeLiteral(line, kPartPrefix) || !TakeNumber(line, h.shard.index) ||
      !TakeLiteral(line, "/") || !TakeNumber(line, h.shard.count) ||
      !TakeLiteral(line, " rows ") || !TakeNumber(line, h.first) ||
      !TakeLiteral(line, "-") || !TakeNumber(line, h.last) ||
      !TakeLiteral(line, " of ") || !TakeNumber(line, h.rows) ||
      !TakeLiteral(line, " grid ") || line.size() != 16 ||
      !TakeNumber(line, h.grid, 16) || !line.empty() || h.shard.count == 0 ||
      h.shard.index >= h.shard.count) {
    return std::nullopt;
  }
  return h;
}

StatusOr<std::string> MergeSweepParts(const std::vector<SweepPart>& parts) {
  if (parts.empty()) {
    return BadParts("no parts to merge");
  }
  std::map<uint32_t, std::pair<const SweepPart*, PartHeader>> by_shard;
  const SweepPart* first = nullptr;
  PartHeader sweep;
  for (const SweepPart& part : parts) {
    const StatusOr<PartHeader> h = HeaderOf(part);
    if (!h.ok()) return h.status();
    if (first == nullptr) {
      first = &part;
      sweep = *h;
    } else if (h->grid != sweep.grid || h->shard.count != sweep.shard.count ||
               h->rows != sweep.rows) {
      return BadParts(fmt::format(
          "{}: {} is of another sweep than {} ({} shards of {} rows, grid "
          "{:016x}; here {} shards of {} rows, grid {:016x}): a different "
          "plan, grid, seed or world",
          part.name, ShardName(*h), first->name, sweep.shard.count, sweep.rows,
          sweep.grid, h->shard.count, h->rows, h->grid));
    }
    auto [it, added] = by_shard.try_emplace(h->shard.index, &part, *h);
    if (!added) {
      return BadParts(fmt::format("{} is given twice: {} and {}", ShardName(*h),
                                  it->second.first->name, part.name));
    }
  }
  if (by_shard.size() != sweep.shard.count) {
    return BadParts(MissingShards(by_shard, sweep));
  }
  std::string merged;
  for (const auto& [index, entry] : by_shard) {
    const auto& [part, h] = entry;
    const std::string_view body =
        std::string_view(part->bytes).substr(part->bytes.find('\n') + 1);
    if (Status checked = CheckBody(*part, h, body); !checked.ok()) {
      return checked;
    }
    merged += body;
  }
  return merged;
}

}  // namespace biimaps::executor::sim
