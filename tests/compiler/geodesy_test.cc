// SPDX-License-Identifier: Apache-2.0
// compiler/geodesy.h against GeographicLib's own CartConvert tool (the
// geographiclib-tools package): the same LocalCartesian conversion, run as
// a separate program on the same points, must agree to the millimetre both
// ways. Skipped, saying so, where CartConvert is not installed.
#include "compiler/geodesy.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace biimaps {
namespace {

constexpr double kMetrePerDegree = 111'320;  // of latitude, within 1 %

bool HaveCartConvert() {
  return std::system("command -v CartConvert >/dev/null 2>&1") == 0;
}

// Runs CartConvert with `args` on `input` lines; its output's numbers, three
// per line.
std::vector<std::array<double, 3>> CartConvert(const std::string& args,
                                               const std::string& input) {
  // One file per test process: CTest runs the tests of this file at once.
  const std::string in_path = ::testing::TempDir() + "/cartconvert-in-" +
                              std::to_string(::getpid()) + ".txt";
  std::ofstream(in_path) << input;
  const std::string command =
      "CartConvert " + args + " -p 9 < '" + in_path + "'";
  FILE* pipe = popen(command.c_str(), "r");
  std::vector<std::array<double, 3>> out;
  if (pipe == nullptr) return out;
  std::array<double, 3> v{};
  while (std::fscanf(pipe, "%lf %lf %lf", &v[0], &v[1], &v[2]) == 3)
    out.push_back(v);
  EXPECT_EQ(pclose(pipe), 0) << command;
  return out;
}

struct Case {
  const char* what;
  double lat0, lon0, h0;
  std::vector<GeoPoint> points;
};

std::vector<Case> Cases() {
  return {
      {"Loch Earn",
       56.384,
       -4.2,
       0,
       {{56.384, -4.2},
        {56.3857962, -4.1995953},
        {56.3837306, -4.2006475},
        {56.393, -4.11},
        {56.0, -4.2},
        {56.784, -4.8},
        {56.1, -3.7}}},
      {"Sydney, 30 m up", -33.86, 151.21, 30, {{-33.9, 151.3}, {-33.5, 151.0}}},
      {"on the antimeridian", 0.5, 179.9, 0, {{0.6, -179.9}, {0.4, 179.7}}},
      {"near the pole", 89.8, 10, 0, {{89.9, 100}, {89.6, -20}}},
  };
}

TEST(GeodesyTest, ToLocalAgreesWithCartConvert) {
  if (!HaveCartConvert()) GTEST_SKIP() << "CartConvert is not installed";
  for (const Case& c : Cases()) {
    std::ostringstream input;
    input.precision(17);
    for (const GeoPoint& p : c.points)
      input << p.lat << ' ' << p.lon << ' ' << c.h0 << '\n';
    std::ostringstream args;
    args.precision(17);
    args << "-l " << c.lat0 << ' ' << c.lon0 << ' ' << c.h0;
    auto expected = CartConvert(args.str(), input.str());
    ASSERT_EQ(expected.size(), c.points.size()) << c.what;
    GeoFrame frame(c.lat0, c.lon0, c.h0);
    for (size_t i = 0; i < c.points.size(); ++i) {
      LocalPoint got = frame.ToLocal(c.points[i].lat, c.points[i].lon);
      EXPECT_NEAR(got.x, expected[i][0], 1e-3) << c.what << " point " << i;
      EXPECT_NEAR(got.y, expected[i][1], 1e-3) << c.what << " point " << i;
    }
  }
}

// ToGeo of a point's x, y against CartConvert's reverse conversion of the
// same x, y and the up that puts it on the datum (the forward's z).
TEST(GeodesyTest, ToGeoAgreesWithCartConvertReverse) {
  if (!HaveCartConvert()) GTEST_SKIP() << "CartConvert is not installed";
  for (const Case& c : Cases()) {
    std::ostringstream args;
    args.precision(17);
    args << "-l " << c.lat0 << ' ' << c.lon0 << ' ' << c.h0;
    std::ostringstream input;
    input.precision(17);
    for (const GeoPoint& p : c.points)
      input << p.lat << ' ' << p.lon << ' ' << c.h0 << '\n';
    auto local = CartConvert(args.str(), input.str());
    ASSERT_EQ(local.size(), c.points.size()) << c.what;
    std::ostringstream back;
    back.precision(17);
    for (const auto& v : local)
      back << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
    auto expected = CartConvert("-r " + args.str(), back.str());
    ASSERT_EQ(expected.size(), c.points.size()) << c.what;
    GeoFrame frame(c.lat0, c.lon0, c.h0);
    for (size_t i = 0; i < c.points.size(); ++i) {
      GeoPoint got = frame.ToGeo(local[i][0], local[i][1]);
      double dlon = std::remainder(got.lon - expected[i][1], 360.0);
      const double scale = std::cos(expected[i][0] * M_PI / 180);
      EXPECT_LT(std::fabs(got.lat - expected[i][0]) * kMetrePerDegree, 1e-3)
          << c.what << " point " << i;
      EXPECT_LT(std::fabs(dlon) * kMetrePerDegree * scale, 1e-3)
          << c.what << " point " << i;
      EXPECT_NEAR(expected[i][2], c.h0, 1e-3) << "not on the datum";
    }
  }
}

TEST(GeodesyTest, ToGeoInvertsToLocal) {
  GeoFrame frame(56.384, -4.2, 0);
  for (double x : {-50'000.0, -75.0, 0.0, 25.0, 49'000.0}) {
    for (double y : {-49'000.0, -30.0, 0.0, 200.0, 50'000.0}) {
      GeoPoint g = frame.ToGeo(x, y);
      LocalPoint back = frame.ToLocal(g.lat, g.lon);
      EXPECT_NEAR(back.x, x, 1e-6) << x << "," << y;
      EXPECT_NEAR(back.y, y, 1e-6) << x << "," << y;
    }
  }
}

TEST(GeodesyTest, Ranges) {
  EXPECT_TRUE(ValidLatitude(-90));
  EXPECT_TRUE(ValidLatitude(90));
  EXPECT_FALSE(ValidLatitude(90.0000001));
  EXPECT_FALSE(ValidLatitude(NAN));
  EXPECT_TRUE(ValidLongitude(-180));
  EXPECT_FALSE(ValidLongitude(180.5));
  EXPECT_FALSE(ValidLongitude(INFINITY));
}

}  // namespace
}  // namespace biimaps
