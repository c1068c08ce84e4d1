// SPDX-License-Identifier: Apache-2.0
// A family of generated MCM plans (docs/experiment.md, "A family of
// generated plans"): lawnmower surveys shaped like plans/mcm-4auv.xml whose
// geometry, fleet and target template are drawn from a seed, so that the
// experiment's result does not rest on one hand-written plan. Every
// parameter is a closed range that each plan draws from uniformly (a
// range of one value fixes it). Same spec and seed, same bytes; the XML
// is returned, never written here.
#ifndef BIIMAPS_EXECUTOR_SIM_MCM_FAMILY_H_
#define BIIMAPS_EXECUTOR_SIM_MCM_FAMILY_H_

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps::executor::sim {

// A closed interval [lo, hi] of one parameter; lo == hi fixes it.
struct ParamRange {
  double lo = 0;
  double hi = 0;
};

// Who is in the fleet. Every kind puts a hovering inspector among the
// first two vehicles, so every fleet size from 2 up can inspect targets.
enum class FleetKind : uint8_t {
  kIdentical,    // every vehicle hovers (sidescan camera hover), one speed
  kRemusNessie,  // transit, hover, transit, hover, ... (two speeds)
  kRandom,       // each vehicle transit or hover by a coin, its own speed
  kAny,          // one of the three above, drawn per plan
};

// "identical", "remus-nessie", "random", "any".
std::string_view FleetKindName(FleetKind kind);
std::optional<FleetKind> ParseFleetKind(std::string_view name);

// The family. Defaults and allowed bounds are documented in
// docs/experiment.md; ValidateMcmFamily enforces the bounds.
struct McmFamilySpec {
  ParamRange legs{8, 16};               // integer, 2..60
  ParamRange leg_length_m{300, 700};    // 100..2000
  ParamRange spacing_m{40, 70};         // 10..300, hi <= 2 * range lo
  ParamRange heading_deg{0, 270};       // 0, 90, 180 or 270
  ParamRange origin_x_m{0, 1000};       // -10000..10000
  ParamRange origin_y_m{0, 1000};       // -10000..10000
  ParamRange depth_m{3, 10};            // 1..100
  ParamRange sidescan_range_m{35, 60};  // 10..200
  uint32_t fleet_size = 4;              // 4..8
  FleetKind fleet = FleetKind::kAny;
  ParamRange transit_speed{1.8, 2.2};  // m/s, 0.3..5
  ParamRange hover_speed{1.2, 1.6};    // m/s, 0.3..5
  ParamRange inspect_s{30, 120};       // integer seconds, 5..1800
};

// One range parameter of the spec: the option that sets it (in `biimaps
// generate mcm` and `biimaps study`), what it is, its field, the grid its
// values are drawn on, and the bounds a range of it must lie in.
struct McmParamInfo {
  std::string_view option;
  std::string_view help;
  ParamRange McmFamilySpec::*field;
  double grid;
  double min;
  double max;
};
// Every range parameter, in the order the options are listed.
std::span<const McmParamInfo> McmFamilyParams();

// "V" (fixed) or "LO:HI"; nullopt when either is not a finite number.
std::optional<ParamRange> ParseParamRange(std::string_view text);
// The inverse: "12" or "8:16".
std::string FormatParamRange(ParamRange r);

// The first violated bound, as "--legs: ..." (the option that sets the
// field, as `biimaps generate mcm` and `biimaps study` spell it); nullopt
// when the spec is valid.
std::optional<std::string> ValidateMcmFamily(const McmFamilySpec& spec);

struct McmVehicle {
  bool hover = false;  // sidescan camera hover; else sidescan only
  double speed = 0;
};

// What one seed drew from a valid spec; values already on the grid the XML
// prints (0.1 m, 90 degrees, 0.01 m/s, 1 s), so the plan holds them
// exactly.
struct McmPlanParams {
  uint64_t seed = 0;
  uint32_t legs = 0;
  double leg_length_m = 0;
  double spacing_m = 0;
  double heading_deg = 0;
  double origin_x_m = 0;
  double origin_y_m = 0;
  double depth_m = 0;
  double sidescan_range_m = 0;
  FleetKind fleet = FleetKind::kRemusNessie;  // never kAny
  std::vector<McmVehicle> vehicles;
  double inspect_s = 0;
};

// REQUIRES: ValidateMcmFamily(spec) is nullopt.
McmPlanParams DrawMcmPlan(const McmFamilySpec& spec, uint64_t seed);

// The plan's XML document, named `name` (escaped here). Lints clean.
std::string McmPlanXml(const McmPlanParams& params, std::string_view name);

// Member `index` (from 0) of the family with seed `family_seed`: its plan
// seed, and its name ("mcm-<family_seed>-<index>", the index zero-padded
// to 3 digits), which is also the stem of its file name.
uint64_t FamilyMemberSeed(uint64_t family_seed, uint32_t index);
std::string FamilyMemberName(uint64_t family_seed, uint32_t index);
// The name of the plan `--seed S` writes: "mcm-seed-<S>".
std::string SeededPlanName(uint64_t seed);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_MCM_FAMILY_H_
