#pragma once
// Small pieces shared by the SVG pictures: a screen point, the convex hull of
// projected box corners, and coordinates printed to 0.1 px.
#include <string>
#include <vector>

namespace ubot::svg {

struct Point {
  double x, y;
};

// Convex hull (Andrew's monotone chain), counter-clockwise in a y-up frame.
std::vector<Point> hull(std::vector<Point> p);

// x with one decimal, for SVG coordinates.
std::string f1(double x);

}  // namespace ubot::svg
