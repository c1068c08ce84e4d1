// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/timeline.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ostream>

namespace biimaps::executor::sim {
namespace {

constexpr int64_t kSecondsPerDay = 86400;

// Days since 1970-01-01 of a proleptic Gregorian date, and back (the
// well-known era arithmetic: 400-year eras of 146097 days starting in
// March, so that the leap day ends a year).
int64_t DaysFromCivil(int64_t y, int64_t m, int64_t d) {
  y -= m <= 2 ? 1 : 0;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const int64_t yoe = y - era * 400;
  const int64_t doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int64_t doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + doe - 719468;
}

struct Civil {
  int64_t y, m, d;
};

Civil CivilFromDays(int64_t z) {
  z += 719468;
  const int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const int64_t doe = z - era * 146097;
  const int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const int64_t mp = (5 * doy + 2) / 153;
  const int64_t d = doy - (153 * mp + 2) / 5 + 1;
  const int64_t m = mp + (mp < 10 ? 3 : -9);
  return Civil{era * 400 + yoe + (m <= 2 ? 1 : 0), m, d};
}

int DaysInMonth(int64_t y, int64_t m) {
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30,
                                  31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  return m == 2 && leap ? 29 : kDays[m - 1];
}

// Exactly `digits` decimal digits at text[at].
bool Digits(std::string_view text, size_t at, size_t digits, int64_t& value) {
  if (at + digits > text.size()) return false;
  for (size_t i = at; i < at + digits; ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
  }
  std::from_chars(text.data() + at, text.data() + at + digits, value);
  return true;
}

size_t CodePoints(std::string_view text) {
  return static_cast<size_t>(std::count_if(
      text.begin(), text.end(),
      [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

// The byte length of the first `n` code points of text (all of it when
// shorter).
size_t PrefixBytes(std::string_view text, size_t n) {
  size_t seen = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      if (seen == n) return i;
      ++seen;
    }
  }
  return text.size();
}

std::string Pad(std::string_view text, size_t width) {
  std::string out(text);
  const size_t n = CodePoints(text);
  if (n < width) out.append(width - n, ' ');
  return out;
}

}  // namespace

std::optional<int64_t> ParseStartTime(std::string_view text) {
  int64_t y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0;
  if (text.size() != 19 || !Digits(text, 0, 4, y) || text[4] != '-' ||
      !Digits(text, 5, 2, mo) || text[7] != '-' || !Digits(text, 8, 2, d) ||
      text[10] != 'T' || !Digits(text, 11, 2, h) || text[13] != ':' ||
      !Digits(text, 14, 2, mi) || text[16] != ':' || !Digits(text, 17, 2, s)) {
    return std::nullopt;
  }
  if (y < 1970 || mo < 1 || mo > 12 || d < 1 || d > DaysInMonth(y, mo) ||
      h > 23 || mi > 59 || s > 59) {
    return std::nullopt;
  }
  return DaysFromCivil(y, mo, d) * kSecondsPerDay + h * 3600 + mi * 60 + s;
}

std::string TimelineStamp(const TimelineOptions& options, double t) {
  const auto s = static_cast<int64_t>(std::floor(t));
  if (!options.start_s) {
    return fmt::format("[{:02}:{:02}:{:02}]", s / 3600, s / 60 % 60, s % 60);
  }
  const int64_t at = *options.start_s + s;
  const int64_t day = at / kSecondsPerDay;  // at >= 0: start from 1970
  const int64_t in_day = at % kSecondsPerDay;
  const Civil c = CivilFromDays(day);
  return fmt::format("[{:04}-{:02}-{:02} {:02}:{:02}:{:02}]", c.y, c.m, c.d,
                     in_day / 3600, in_day / 60 % 60, in_day % 60);
}

std::vector<std::string> WrapText(std::string_view text, uint32_t width) {
  std::vector<std::string> lines;
  std::string line;
  size_t line_n = 0;
  auto flush = [&] {
    if (line_n > 0) lines.push_back(std::move(line));
    line.clear();
    line_n = 0;
  };
  while (!text.empty()) {
    const size_t space = text.find(' ');
    std::string_view word = text.substr(0, space);
    text = space == std::string_view::npos ? std::string_view()
                                           : text.substr(space + 1);
    if (word.empty()) continue;
    size_t n = CodePoints(word);
    if (line_n > 0 && line_n + 1 + n > width) flush();
    while (n > width) {  // a word longer than a line: cut it
      flush();
      const size_t cut = PrefixBytes(word, width);
      lines.emplace_back(word.substr(0, cut));
      word.remove_prefix(cut);
      n -= width;
    }
    if (n == 0) continue;
    if (line_n > 0) {
      line += ' ';
      ++line_n;
    }
    line += word;
    line_n += n;
  }
  flush();
  return lines;
}

TimelineWriter::TimelineWriter(TimelineOptions options,
                               std::vector<std::string> vehicles,
                               double max_time_s, std::ostream& out)
    : options_(options),
      vehicles_(std::move(vehicles)),
      out_(out),
      time_width_(std::max<size_t>(
          4, CodePoints(TimelineStamp(options, std::max(0.0, max_time_s))))) {
  options_.column_width = std::max<uint32_t>(options_.column_width, 8);
}

void TimelineWriter::Comment(std::string_view line) { out_ << line << '\n'; }

// One table row: `first` in the time column, cells[c] (wrapped lines)
// in vehicle column c; as many lines as the tallest cell, each ending
// after its last non-empty cell.
void TimelineWriter::Row(std::string_view first,
                         const std::vector<std::vector<std::string>>& cells) {
  size_t height = 1;
  for (const auto& cell : cells) height = std::max(height, cell.size());
  for (size_t k = 0; k < height; ++k) {
    size_t last = 0;  // one past the last column with text on this line
    for (size_t c = 0; c < cells.size(); ++c) {
      if (k < cells[c].size()) last = c + 1;
    }
    std::string line = Pad(k == 0 ? first : "", time_width_);
    for (size_t c = 0; c < last; ++c) {
      const std::string_view text =
          k < cells[c].size() ? std::string_view(cells[c][k]) : "";
      line += " | ";
      line +=
          c + 1 == last ? std::string(text) : Pad(text, options_.column_width);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out_ << line << '\n';
  }
}

void TimelineWriter::TableHeader() {
  header_done_ = true;
  std::vector<std::vector<std::string>> names;
  for (const std::string& name : vehicles_) {
    names.push_back(WrapText(name, options_.column_width));
  }
  Row("Time", names);
  std::string rule(time_width_, '-');
  for (size_t c = 0; c < vehicles_.size(); ++c) {
    rule += "-+-";
    rule.append(options_.column_width, '-');
  }
  out_ << rule << '\n';
}

void TimelineWriter::Event(double t, uint32_t vehicle, std::string_view text) {
  if (options_.format == TimelineFormat::kLines) {
    out_ << TimelineStamp(options_, t) << ' '
         << (vehicle < vehicles_.size() ? vehicles_[vehicle] : "") << ": "
         << text << '\n';
    return;
  }
  if (!header_done_) TableHeader();
  std::vector<std::vector<std::string>> cells(
      std::min<size_t>(vehicle + 1, vehicles_.size()));
  if (vehicle < cells.size()) {
    cells[vehicle] = WrapText(text, options_.column_width);
  }
  Row(TimelineStamp(options_, t), cells);
}

}  // namespace biimaps::executor::sim
