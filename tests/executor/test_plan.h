// SPDX-License-Identifier: Apache-2.0
// Plans for executor tests, written as XML and built by the real front end.
#ifndef BIIMAPS_TESTS_EXECUTOR_TEST_PLAN_H_
#define BIIMAPS_TESTS_EXECUTOR_TEST_PLAN_H_

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "tests/test_plan_parse.h"

namespace biimaps::executor::testing {

// The plan of `xml` (schema-validated), which must have no front-end
// diagnostic at all.
using ::biimaps::testing::ParseClean;

// A waypoint goal at (x, y, 0), with extra attributes and children.
inline std::string Waypoint(std::string_view name, double x, double y,
                            std::string_view attributes = "",
                            std::string_view before_operation = "") {
  return "<goal name=\"" + std::string(name) + "\" " + std::string(attributes) +
         ">" + std::string(before_operation) +
         "<operation><waypoint><request><coordinate x=\"" + std::to_string(x) +
         "\" y=\"" + std::to_string(y) +
         "\"/></request></waypoint></operation></goal>";
}

}  // namespace biimaps::executor::testing

#endif  // BIIMAPS_TESTS_EXECUTOR_TEST_PLAN_H_
