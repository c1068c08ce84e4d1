// SPDX-License-Identifier: Apache-2.0
// Generators of the hostile shapes whose cost once grew with the square of
// their size (docs/security.md, "What hardening found"), shared by
// tests/compiler/hostile_round2_test.cc (behaviour) and
// bench/hostile_bench.cc (the x1/x2/x4 scaling family).
#ifndef BIIMAPS_TESTS_COMPILER_HOSTILE_SHAPES_H_
#define BIIMAPS_TESTS_COMPILER_HOSTILE_SHAPES_H_

#include <cstddef>
#include <string>

namespace biimaps::testing {

// A goal whose condition nests `depth` <and>s: over 1 MiB at 100,000.
inline std::string DeepPlan(size_t depth) {
  std::string xml = "<plan name=\"deep\" format=\"1\">\n<goal name=\"root\">\n";
  xml += "<condition>";
  for (size_t i = 0; i < depth; ++i) xml += "<and>";
  xml += "<completed ref=\"root\"/>";
  for (size_t i = 0; i < depth; ++i) xml += "</and>";
  xml += "</condition>\n</goal>\n</plan>\n";
  return xml;
}

// One <goal> with `count` attributes the schema does not know.
inline std::string ManyAttributesPlan(size_t count) {
  std::string xml = "<plan name=\"p\" format=\"1\">\n<goal name=\"g\"";
  for (size_t i = 0; i < count; ++i) {
    xml += " a" + std::to_string(i) + "=\"1\"";
  }
  xml += "/>\n</plan>\n";
  return xml;
}

// `count` sibling goals on one line, each with an unknown attribute; the
// line holds non-ASCII names, so columns are not bytes.
inline std::string OneLinePlan(size_t count) {
  std::string xml = R"(<plan name="p" format="1"><goal name="root">)";
  for (size_t i = 0; i < count; ++i) {
    xml += "<goal name=\"\xC3\xA9t\xC3\xA9" + std::to_string(i) +
           R"(" bogus="1"/>)";
  }
  xml += "</goal></plan>\n";
  return xml;
}

// `goals` waypoint goals under one root and `vehicles` identical vehicles.
inline std::string FleetPlan(size_t goals, size_t vehicles) {
  std::string xml = "<plan name=\"p\" format=\"1\">\n<fleet>\n";
  for (size_t v = 0; v < vehicles; ++v) {
    xml += "<vehicle name=\"v" + std::to_string(v) + "\" id=\"" +
           std::to_string(v + 1) + "\" speed=\"1.5\"/>\n";
  }
  xml += "</fleet>\n<goal name=\"root\">\n";
  for (size_t g = 0; g < goals; ++g) {
    xml += "<goal name=\"g" + std::to_string(g) +
           "\"><operation><waypoint><request><coordinate x=\"0\" y=\"20\" "
           "z=\"0\"/></request></waypoint></operation></goal>\n";
  }
  xml += "</goal>\n</plan>\n";
  return xml;
}

}  // namespace biimaps::testing

#endif  // BIIMAPS_TESTS_COMPILER_HOSTILE_SHAPES_H_
