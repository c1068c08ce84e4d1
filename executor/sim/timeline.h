// SPDX-License-Identifier: Apache-2.0
// The timeline of a simulated mission as text, as the paper's Figure 11
// prints one (docs/experiment.md, "What a timeline looks like"): either
// one line per event, `[hh:mm:ss] Vehicle: text` (the default), or a table
// with a time column and one column per vehicle. Stamps are mission time
// from 00:00:00, or clock times `[YYYY-MM-DD hh:mm:ss]` from a given start.
#ifndef BIIMAPS_EXECUTOR_SIM_TIMELINE_H_
#define BIIMAPS_EXECUTOR_SIM_TIMELINE_H_

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps::executor::sim {

enum class TimelineFormat : uint8_t { kLines, kColumns };

struct TimelineOptions {
  TimelineFormat format = TimelineFormat::kLines;
  // Seconds since 1970-01-01T00:00:00 (UTC, no leap seconds) of mission
  // time 0; nullopt: stamps are mission time, [hh:mm:ss].
  std::optional<int64_t> start_s;
  // Keep the "Got a status update from: ..." lines.
  bool status_lines = true;
  // Width of a vehicle's column in code points (kColumns); texts are
  // wrapped at spaces, a word longer than this is cut. REQUIRES >= 8.
  uint32_t column_width = 36;
};

// "2008-10-02T12:32:41" (a valid date and time, years 1970..9999) as
// seconds since 1970-01-01T00:00:00; nullopt otherwise.
std::optional<int64_t> ParseStartTime(std::string_view text);

// The stamp of mission time t (whole seconds, rounded down): "[00:04:32]"
// or, with a start, "[2008-10-02 12:37:13]". Hours of mission time take
// at least two digits.
std::string TimelineStamp(const TimelineOptions& options, double t);

// Splits `text` into lines of at most `width` code points, at spaces;
// a word longer than `width` is cut into pieces of `width` code points.
std::vector<std::string> WrapText(std::string_view text, uint32_t width);

// Writes the events of one mission. Lines starting with '#' (the
// simulator's header and summary) pass through unchanged.
class TimelineWriter {
 public:
  // `vehicles`: the names of the vehicles taking part, by fleet index;
  // `max_time_s`: the run's time limit, which fixes the width of the time
  // column. `out` must outlive the writer.
  TimelineWriter(TimelineOptions options, std::vector<std::string> vehicles,
                 double max_time_s, std::ostream& out);
  void Comment(std::string_view line);  // without the '\n'
  void Event(double t, uint32_t vehicle, std::string_view text);
  [[nodiscard]] const TimelineOptions& options() const { return options_; }

 private:
  void TableHeader();
  void Row(std::string_view first,
           const std::vector<std::vector<std::string>>& cells);

  TimelineOptions options_;
  std::vector<std::string> vehicles_;
  std::ostream& out_;
  size_t time_width_ = 0;
  bool header_done_ = false;
};

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_TIMELINE_H_
