#pragma once
// The planar polygonal objects of the poking study ([E]: "a pushed object is
// defined as a planar polygonal object"). Outlines are counter-clockwise in
// the object frame, whose origin is the area centroid; the object's motion
// (dx, dy, dθ) is that frame's. Sizes are ours: [E] gives none.
#include <Eigen/Core>

#include <string>
#include <vector>

namespace oac::learning {

using Vec2 = Eigen::Vector2d;

struct Shape {
  std::string name;
  std::vector<Vec2> outline;                // CCW, area centroid at the origin
  std::vector<std::vector<Vec2>> pieces;    // convex pieces covering the outline (MuJoCo collides convex geoms)
  Vec2 marker{0, 0};                        // centre of the orientation marker on the top face
};

// square (8 cm), rectangle (10 x 6 cm), triangle (isosceles, 10 cm base, 9 cm
// high), l_shape (10 x 10 cm, 4 cm arms) and pentagon (irregular, ~11 cm).
const std::vector<std::string>& shape_names();
Shape make_shape(const std::string& name);

// v turned by angle a (rad) about the origin.
Vec2 rotate(const Vec2& v, double a);

double perimeter(const std::vector<Vec2>& outline);
double area(const std::vector<Vec2>& outline);
// Second moment of area about the centroid (m^4): J = ∫ r² dA.
double polar_moment(const std::vector<Vec2>& outline);
bool inside(const std::vector<Vec2>& outline, const Vec2& p);
// Distance from p to the outline's boundary (unsigned).
double boundary_distance(const std::vector<Vec2>& outline, const Vec2& p);

// The point at arc length s (wrapped into [0, perimeter)) along the outline,
// from vertex 0, and the inward unit normal of the edge it lies on.
struct BoundaryPoint {
  Vec2 point;
  Vec2 inward_normal;
  int edge = 0;
};
BoundaryPoint boundary_point(const std::vector<Vec2>& outline, double s);

}  // namespace oac::learning
