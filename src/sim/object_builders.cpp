// The object types: each type's parts from an instance's sizes, its circular
// edges, and the type table (parameters, defaults, bounds and sources).
//
// Round walls (cups, bowls, cans, plate rims) are rings of thin boxes rather
// than cylinders: MuJoCo 2.2.2 collides a box finger with a cylinder through a
// single-point convex test, whereas box-box contacts give the multi-point
// patches a parallel-jaw grasp needs, and a ring leaves the brim open so it is a
// real edge for the fingers and the cameras. See docs/objects.md.
#include <algorithm>
#include <cmath>

#include "core/numeric.hpp"
#include "sim/objects_parts.hpp"

namespace oac::sim::object_parts {
namespace {

// Segments per ring. Every pair of geoms of two bodies that MuJoCo 2.2.2's
// broad phase lets through is tested (it has no mid phase), so two vessels
// side by side cost segments x segments tests per step, and every segment
// near the floor a plane test: the counts keep a ring round to within 2.5 %
// of its radius (14-gon: 1.0 mm on a 40 mm mug) or, for the wide vessels,
// within 2 % (16-gon: 2.1 mm on the 110 mm plate), down from 20-32 segments
// (0.3-0.5 mm). docs/performance.md has the cost and the settling statistics.
constexpr int kRingSegments = 14;       // cups, mugs, glasses, cans, tins, vases, the bottle
constexpr int kWideRingSegments = 16;   // bowls, the pan, the plate rim
constexpr int kSmallRingSegments = 8;   // the bottle's neck and cap (12-16 mm radius)

// Walls of vessels stop this far above the floor so an upright vessel stands
// on its bottom disc alone: a ring of boxes touching the floor would add four
// contacts per segment (~80 per cup) for no change in behaviour.
constexpr double kWallClearance = 0.001;

// ---------------------------------------------------------------------------
// Circular edges (scoring only), from the same sizes the builders use

// The bottle's proportions, shared by build_bottle and its circles.
constexpr double kBottleCapHeight = 0.022, kBottleNeckHeight = 0.025;
double bottle_shoulder_height(double r, double neck_r) { return 1.2 * (r - neck_r); }

ObjectCircle edge(std::string name, double z, double outer, double inner, bool brim) {
  ObjectCircle c;
  c.name = std::move(name);
  c.centre = {0, 0, z};
  c.outer_radius = outer;
  c.inner_radius = inner;
  c.brim = brim;
  return c;
}

// The rim of a wall from `r_bottom` (foot) to `r_top` (brim) of thickness
// `wall`: add_wall puts the outer face on the radii, so the inner face lies
// wall / cos(tilt) further in.
ObjectCircle rim(double r_bottom, double r_top, double height, double wall) {
  const double tilt = std::atan2(r_top - r_bottom, height);
  return edge("brim", height, r_top, r_top - wall / std::cos(tilt), true);
}

}  // namespace

std::vector<ObjectCircle> circles_of(const std::string& type, const Sizes& s) {
  if (type == "mug" || type == "tin")
    return {rim(s("radius"), s("radius"), s("height"), s("wall")), edge("foot", 0, s("radius"), s("radius"), false)};
  if (type == "cup" || type == "glass" || type == "bowl" || type == "large_bowl" || type == "vase")
    return {rim(s("base_radius"), s("radius"), s("height"), s("wall")),
            edge("foot", 0, s("base_radius"), s("base_radius"), false)};
  if (type == "plate")
    return {rim(s("base_radius"), s("radius"), s("height"), s("thickness")),
            edge("foot", 0, s("base_radius"), s("base_radius"), false)};
  if (type == "pan") {
    const double rb = s("radius") - 0.15 * s("height");  // as build_pan
    return {rim(rb, s("radius"), s("height"), s("wall")), edge("foot", 0, rb, rb, false)};
  }
  if (type == "can") {
    const double r = s("radius"), wall = s("wall");
    return {rim(r, r, s("height"), wall), edge("lid", s("height") - s("rim_depth"), r - wall, r - wall, false),
            edge("foot", 0, r, r, false)};
  }
  if (type == "bottle") {
    // As build_bottle: the cap is a ring of radius neck + 3 mm with a top disc.
    const double h = s("height"), r = s("radius"), rn = s("neck_radius");
    const double cap_r = rn + 0.003;
    const double z_shoulder = h - kBottleCapHeight - kBottleNeckHeight - bottle_shoulder_height(r, rn);
    return {edge("cap", h, cap_r, cap_r, false), edge("shoulder", z_shoulder, r, r, false),
            edge("foot", 0, r, r, false)};
  }
  return {};
}

namespace {

// ---------------------------------------------------------------------------
// The types

std::vector<Part> build_mug(const Sizes& s) {
  std::vector<Part> parts;
  const double r = s("radius"), h = s("height"), wall = s("wall"), bottom = s("bottom");
  add_disc(parts, "bottom", r - wall / 2, 0, bottom);
  add_wall(parts, "wall", r, r, kWallClearance, h, wall, kRingSegments);
  add_arc_handle(parts, r, r, wall, 0.22 * h, 0.82 * h, s("handle_reach"), s("handle_radius"));
  return parts;
}

std::vector<Part> build_cup(const Sizes& s) {
  std::vector<Part> parts;
  const double r = s("radius"), rb = s("base_radius"), h = s("height"), wall = s("wall");
  add_disc(parts, "bottom", rb - wall / 2, 0, s("bottom"));
  add_wall(parts, "wall", rb, r, kWallClearance, h, wall, kRingSegments);
  const double z_low = 0.30 * h, z_high = 0.85 * h;
  auto radius_at = [&](double z) { return rb + (r - rb) * z / h; };
  add_arc_handle(parts, radius_at(z_low), radius_at(z_high), wall, z_low, z_high, s("handle_reach"),
                 s("handle_radius"));
  return parts;
}

std::vector<Part> build_glass(const Sizes& s) {
  std::vector<Part> parts;
  const double wall = s("wall");
  add_disc(parts, "bottom", s("base_radius") - wall / 2, 0, s("bottom"));
  add_wall(parts, "wall", s("base_radius"), s("radius"), kWallClearance, s("height"), wall, kRingSegments);
  return parts;
}

std::vector<Part> build_bowl_with(const Sizes& s, int segments) {
  std::vector<Part> parts;
  const double wall = s("wall");
  add_disc(parts, "bottom", s("base_radius") - wall / 2, 0, s("bottom"));
  add_wall(parts, "wall", s("base_radius"), s("radius"), kWallClearance, s("height"), wall, segments);
  return parts;
}
std::vector<Part> build_bowl(const Sizes& s) { return build_bowl_with(s, kWideRingSegments); }
std::vector<Part> build_large_bowl(const Sizes& s) { return build_bowl_with(s, kWideRingSegments); }

std::vector<Part> build_plate(const Sizes& s) {
  std::vector<Part> parts;
  const double t = s("thickness"), rb = s("base_radius");
  add_disc(parts, "bottom", rb - t / 2, 0, t);
  add_wall(parts, "rim", rb, s("radius"), kWallClearance, s("height"), t, kWideRingSegments);
  return parts;
}

std::vector<Part> build_pan(const Sizes& s) {
  std::vector<Part> parts;
  const double r = s("radius"), h = s("height"), wall = s("wall");
  const double rb = r - 0.15 * h;  // a slight flare, as on a frying pan
  add_disc(parts, "bottom", rb - wall / 2, 0, s("bottom"));
  add_wall(parts, "wall", rb, r, kWallClearance, h, wall, kWideRingSegments);
  const double len = s("handle_length"), ht = s("handle_thickness"), hw = s("handle_width");
  const double embed = wall;  // into the wall, so the handle is joined to it
  parts.push_back(make_part("handle", Shape::box, {(len + embed) / 2, hw / 2, ht / 2},
                            {r - embed + (len + embed) / 2, 0, h - ht / 2 - 0.002}));
  return parts;
}

std::vector<Part> build_tin(const Sizes& s) {
  std::vector<Part> parts;
  const double r = s("radius"), wall = s("wall");
  add_disc(parts, "bottom", r - wall / 2, 0, s("bottom"));
  add_wall(parts, "wall", r, r, kWallClearance, s("height"), wall, kRingSegments);
  return parts;
}

std::vector<Part> build_can(const Sizes& s) {
  std::vector<Part> parts;
  const double r = s("radius"), h = s("height"), wall = s("wall");
  add_disc(parts, "bottom", r - wall / 2, 0, 2 * wall);
  add_wall(parts, "wall", r, r, kWallClearance, h, wall, kRingSegments);
  // The lid sits below the rim, so the rim stays an edge a finger can catch.
  add_disc(parts, "lid", r - wall / 2, h - s("rim_depth") - 2 * wall, 2 * wall);
  return parts;
}

std::vector<Part> build_vase(const Sizes& s) {
  std::vector<Part> parts;
  const double wall = s("wall");
  add_disc(parts, "bottom", s("base_radius") - wall / 2, 0, s("bottom"));
  add_wall(parts, "wall", s("base_radius"), s("radius"), kWallClearance, s("height"), wall, kRingSegments);
  return parts;
}

// Body, shoulder, neck and the cap the thesis calls "the black top" (object 4).
std::vector<Part> build_bottle(const Sizes& s) {
  std::vector<Part> parts;
  const double r = s("radius"), h = s("height"), rn = s("neck_radius"), wall = s("wall");
  const double cap_h = kBottleCapHeight, neck_h = kBottleNeckHeight, shoulder_h = bottle_shoulder_height(r, rn);
  const double z_shoulder = h - cap_h - neck_h - shoulder_h;
  const double z_neck = z_shoulder + shoulder_h;
  add_disc(parts, "bottom", r - wall / 2, 0, 2 * wall);
  add_wall(parts, "wall", r, r, kWallClearance, z_shoulder, wall, kRingSegments);
  add_wall(parts, "shoulder", r, rn, z_shoulder, z_neck, wall, kRingSegments);
  add_wall(parts, "neck", rn, rn, z_neck, z_neck + neck_h + 0.004, wall, kSmallRingSegments);
  // The cap is a short ring with a top disc, like a real screw cap: a ring
  // gives a finger one or two box-box patches where crossed solid boxes
  // would each add their own.
  const double cap_r = rn + 0.003, cap_wall = 0.003;
  const size_t first_cap = parts.size();
  add_wall(parts, "cap", cap_r, cap_r, h - cap_h, h, cap_wall, kSmallRingSegments);
  add_disc(parts, "cap_top", cap_r - cap_wall / 2, h - 0.004, 0.004);
  for (size_t i = first_cap; i < parts.size(); ++i) parts[i].rgba = std::array<double, 4>{0.06, 0.06, 0.07, 1};
  return parts;
}

std::vector<Part> build_box(const Sizes& s) {
  const double l = s("length"), w = s("width"), h = s("height");
  return {make_part("body", Shape::box, {l / 2, w / 2, h / 2}, {0, 0, h / 2})};
}

// A milk carton: a square-section body and a 45-degree gable roof with a fin.
std::vector<Part> build_carton(const Sizes& s) {
  const double w = s("width"), d = s("depth"), h = s("height");
  const double gable = d / 2;
  const double body_h = h - gable - 0.008;
  std::vector<Part> parts;
  parts.push_back(make_part("body", Shape::box, {w / 2, d / 2, body_h / 2}, {0, 0, body_h / 2}));
  // A square prism turned 45 degrees about X: its upper half is the gable.
  const double half_diag = d / (2 * std::sqrt(2.0));
  Part roof = make_part("gable", Shape::box, {w / 2, half_diag, half_diag}, {0, 0, body_h},
                        axis_angle({1, 0, 0}, kPi / 4));
  roof.mass_weight /= 2;  // the lower half lies inside the body
  parts.push_back(roof);
  parts.push_back(make_part("fin", Shape::box, {w / 2, 0.0015, 0.0055}, {0, 0, body_h + gable + 0.0025}));
  return parts;
}

std::vector<Part> build_heavy_block(const Sizes& s) { return build_box(s); }

std::vector<Part> build_thin_plate(const Sizes& s) {
  const double l = s("length"), w = s("width"), t = s("thickness");
  return {make_part("body", Shape::box, {l / 2, w / 2, t / 2}, {0, 0, t / 2})};
}

// Object 9: wide, many edges, few concavities, a carrying handle on top.
std::vector<Part> build_toolbox(const Sizes& s) {
  const double l = s("length"), w = s("width"), h = s("height"), hh = s("handle_height");
  const double lid_t = 0.012, body_h = h - lid_t;
  const double bar_r = 0.008, post = 0.012;
  std::vector<Part> parts;
  parts.push_back(make_part("body", Shape::box, {l / 2, w / 2, body_h / 2}, {0, 0, body_h / 2}));
  parts.push_back(make_part("lid", Shape::box, {0.45 * l, 0.43 * w, lid_t / 2}, {0, 0, body_h + lid_t / 2}));
  const double x_post = 0.28 * l;
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? -x_post : x_post;
    parts.push_back(make_part("post" + std::to_string(side), Shape::box, {post / 2, post / 2, hh / 2},
                              {x, 0, h + hh / 2}));
    // Latches on the front face add edges, as on a real case.
    parts.push_back(make_part("latch" + std::to_string(side), Shape::box, {0.010, 0.003, 0.008},
                              {x, w / 2 + 0.002, body_h - 0.010}));
  }
  parts.push_back(capsule_between("bar", {-x_post, 0, h + hh - bar_r}, {x_post, 0, h + hh - bar_r}, bar_r));
  return parts;
}

std::vector<Part> build_ball(const Sizes& s) {
  const double r = s("radius");
  return {make_part("body", Shape::sphere, {r, 0, 0}, {0, 0, r})};
}

// Blade and handle lying flat along X, the blade on +X.
std::vector<Part> build_knife(const Sizes& s) {
  const double total = s("length"), handle_l = 0.45 * total, blade_l = total - handle_l;
  const double bw = s("blade_width"), ht = s("handle_thickness");
  const double blade_t = 0.002;
  return {make_part("handle", Shape::box, {handle_l / 2, 0.009, ht / 2}, {-total / 2 + handle_l / 2, 0, ht / 2}),
          make_part("blade", Shape::box, {blade_l / 2 + 0.005, bw / 2, blade_t / 2},
                    {total / 2 - blade_l / 2 - 0.005, 0, blade_t / 2})};
}

// A steel disc, one of the "metal items" [D] §III-C filled its cup with.
std::vector<Part> build_weight_disc(const Sizes& s) {
  return {make_part("body", Shape::cylinder, {s("radius"), s("thickness") / 2, 0}, {0, 0, s("thickness") / 2})};
}

// The plastic cup of [D] §III-D, which the fingers squeeze: the rigid base
// here (the parts), its wall in add_elastic_cup_wall (objects_spec.cpp).
std::vector<Part> build_elastic_cup_base(const Sizes& s) {
  return {make_part("base", Shape::cylinder, {s("base_radius"), 0.002, 0}, {0, 0, 0.002})};
}

// A bowl (a flattened ellipsoid) and a flat handle, lying on the floor along X.
std::vector<Part> build_spoon(const Sizes& s) {
  const double total = s("length"), bl = s("bowl_length"), bw = s("bowl_width");
  const double bowl_h = 0.006, handle_t = s("handle_thickness");
  const double handle_l = total - bl + 0.006;  // overlaps the bowl a little
  return {make_part("bowl", Shape::ellipsoid, {bl / 2, bw / 2, bowl_h}, {total / 2 - bl / 2, 0, bowl_h}),
          make_part("handle", Shape::box, {handle_l / 2, 0.006, handle_t / 2},
                    {-total / 2 + handle_l / 2, 0, handle_t / 2})};
}

// A phone lying screen down (the camera bump up, so it rests flat): a slab
// with rounded corners (two crossed boxes and four corner cylinders, the
// outline of a rounded rectangle) and a low camera block near one end.
std::vector<Part> build_phone(const Sizes& s) {
  const double l = s("length"), w = s("width"), t = s("thickness");
  const double r = std::min(s("corner_radius"), 0.45 * std::min(l, w));
  const double bump_h = s("bump_height");
  std::vector<Part> parts;
  parts.push_back(make_part("body", Shape::box, {l / 2 - r, w / 2, t / 2}, {0, 0, t / 2}));
  // The two ends beyond the corner centres, between the cylinders (no overlap with the body).
  for (int side = 0; side < 2; ++side) {
    const double x = (side == 0 ? -1 : 1) * (l / 2 - r / 2);
    parts.push_back(make_part("end" + std::to_string(side), Shape::box, {r / 2, w / 2 - r, t / 2}, {x, 0, t / 2}));
  }
  for (int k = 0; k < 4; ++k) {
    const double x = (k % 2 ? 1 : -1) * (l / 2 - r), y = (k / 2 ? 1 : -1) * (w / 2 - r);
    Part c = make_part("corner" + std::to_string(k), Shape::cylinder, {r, t / 2, 0}, {x, y, t / 2});
    c.mass_weight /= 4;  // three quarters lie inside the body or an end
    parts.push_back(c);
  }
  // The camera block: a square of 0.35 of the width in the corner of the +X end.
  const double side_len = 0.35 * w, margin = 0.1 * w;
  parts.push_back(make_part("camera", Shape::box, {side_len / 2, side_len / 2, bump_h / 2},
                            {l / 2 - margin - side_len / 2, w / 2 - margin - side_len / 2, t + bump_h / 2}));
  return parts;
}

// The lid's geometry, shared by build_laptop and its tests' reasoning: the
// lid turns by `lid_angle_deg` about the hinge line (along X) at the base's
// back edge; 0 is closed, 90 upright, more leans it back.
struct LaptopLid {
  Vec3 hinge;      // the lid's screen face meets the base here (body frame)
  Vec3 along;      // unit, from the hinge up the lid
  Vec3 through;    // unit, from the screen face to the lid's back
};
LaptopLid laptop_lid(const Sizes& s) {
  const double d = s("depth"), base_t = s("base_thickness"), lid_t = s("lid_thickness");
  const double a = s("lid_angle_deg") * kPi / 180;
  LaptopLid lid;
  lid.along = {0, std::cos(a), std::sin(a)};
  lid.through = {0, -std::sin(a), std::cos(a)};
  // The lid's foot sits in the base's back edge, its back face flush with the
  // base's back face, and its lowest edge at least half the base's thickness
  // above the floor (a lid leaning far back must not reach under the base).
  const double z = std::max(base_t - lid_t / 2, base_t / 2 - std::cos(a) * lid_t);
  lid.hinge = {0, -d / 2 + std::sin(a) * lid_t, z};
  return lid;
}

// A laptop standing open: base slab and lid slab, hinged at the base's back
// edge. The hinge is rigid here (a real laptop's friction hinge holds the lid
// where it is put); the opening is a parameter.
std::vector<Part> build_laptop(const Sizes& s) {
  const double w = s("width"), d = s("depth"), base_t = s("base_thickness"), lid_t = s("lid_thickness");
  const LaptopLid lid = laptop_lid(s);
  std::vector<Part> parts;
  parts.push_back(make_part("base", Shape::box, {w / 2, d / 2, base_t / 2}, {0, 0, base_t / 2}));
  const double len = d;  // the lid covers the base when closed
  const Vec3 centre{0, lid.hinge[1] + lid.along[1] * len / 2 + lid.through[1] * lid_t / 2,
                    lid.hinge[2] + lid.along[2] * len / 2 + lid.through[2] * lid_t / 2};
  // A box's local Y along the lid, local Z through it: a turn about X by the opening.
  parts.push_back(make_part("lid", Shape::box, {w / 2, len / 2, lid_t / 2}, centre,
                            axis_angle({1, 0, 0}, s("lid_angle_deg") * kPi / 180)));
  return parts;
}

// ---------------------------------------------------------------------------
// The type table

ObjectParam param(std::string name, double def, double lo, double hi, std::string doc) {
  return {std::move(name), def, lo, hi, std::move(doc)};
}

}  // namespace

std::vector<TypeSpec> type_specs() {
  using P = std::vector<ObjectParam>;
  auto type = [](std::string name, std::string description, std::string source, P params, double mass,
                 double friction, std::array<double, 4> rgba, PartBuilder build) {
    ObjectType t;
    t.name = std::move(name);
    t.description = std::move(description);
    t.source = std::move(source);
    t.params = std::move(params);
    t.default_mass = mass;
    t.default_friction = friction;
    t.default_rgba = rgba;
    return TypeSpec{std::move(t), build};
  };
  const auto handle_params = [](double reach, double radius) {
    return P{param("handle_reach", reach, 0.020, 0.050, "how far the handle stands out of the wall"),
             param("handle_radius", radius, 0.003, 0.008, "radius of the handle's tube")};
  };
  auto with = [](P a, const P& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };

  std::vector<TypeSpec> specs;
  specs.push_back(type(
      "mug", "cylindrical mug with a D-shaped handle, open at the top",
      "thesis [F] Fig. 7.1, object 1 (a mug: contours from its handle and its body)",
      with(P{param("radius", 0.040, 0.025, 0.060, "outer radius of the wall"),
             param("height", 0.095, 0.050, 0.150, "height of the brim above the floor"),
             param("wall", 0.004, 0.002, 0.008, "wall thickness"),
             param("bottom", 0.006, 0.003, 0.015, "bottom thickness")},
           handle_params(0.028, 0.006)),
      0.30, 0.8, {0.80, 0.14, 0.12, 1}, build_mug));
  specs.push_back(type(
      "box", "closed rectangular box lying flat (a tea or cereal box)",
      "thesis [F] Fig. 7.1, object 2 (closed top surface, two long top edges an EGA 1 grasp could take)",
      P{param("length", 0.100, 0.040, 0.200, "extent along X"),
        param("width", 0.050, 0.020, 0.065, "extent along Y (within the 68 mm opening)"),
        param("height", 0.060, 0.020, 0.150, "extent along Z")},
      0.15, 0.8, {0.95, 0.75, 0.10, 1}, build_box));
  specs.push_back(type(
      "pan", "shallow toy frying pan with a long flat handle",
      "thesis [F] Fig. 7.1, object 3 (low object with a handle; grasps close to the floor)",
      P{param("radius", 0.065, 0.040, 0.090, "outer radius at the brim"),
        param("height", 0.030, 0.015, 0.050, "height of the brim"),
        param("wall", 0.004, 0.002, 0.008, "wall thickness"),
        param("bottom", 0.005, 0.003, 0.010, "bottom thickness"),
        param("handle_length", 0.090, 0.040, 0.140, "handle length out of the wall"),
        param("handle_width", 0.020, 0.010, 0.030, "handle width"),
        param("handle_thickness", 0.008, 0.004, 0.012, "handle thickness")},
      0.20, 0.8, {0.55, 0.10, 0.12, 1}, build_pan));
  specs.push_back(type(
      "bottle", "bottle with shoulder, neck and a black cap",
      "thesis [F] Fig. 7.1, object 4 (grasped by its black top)",
      P{param("radius", 0.030, 0.020, 0.040, "outer radius of the body"),
        param("height", 0.220, 0.120, 0.300, "total height to the top of the cap"),
        param("neck_radius", 0.012, 0.008, 0.018, "outer radius of the neck"),
        param("wall", 0.003, 0.002, 0.005, "wall thickness")},
      0.35, 0.8, {0.15, 0.55, 0.25, 1}, build_bottle));
  specs.push_back(type(
      "cup", "flared cup with a small handle, open at the top",
      "thesis [F] Fig. 7.1, object 5 (shape not described in the text; modelled as a flared cup)",
      with(P{param("radius", 0.042, 0.030, 0.055, "outer radius at the brim"),
             param("base_radius", 0.030, 0.020, 0.045, "outer radius at the foot"),
             param("height", 0.070, 0.040, 0.110, "height of the brim"),
             param("wall", 0.003, 0.002, 0.006, "wall thickness"),
             param("bottom", 0.005, 0.003, 0.012, "bottom thickness")},
           handle_params(0.022, 0.005)),
      0.12, 0.8, {0.95, 0.85, 0.20, 1}, build_cup));
  specs.push_back(type(
      "ball", "solid ball (toy fruit)",
      "thesis [F] Fig. 7.1, object 6 (usually only one contour, so no grasp hypothesis; modelled as a ball)",
      P{param("radius", 0.035, 0.020, 0.050, "radius")},
      0.08, 1.0, {0.95, 0.50, 0.10, 1}, build_ball));
  specs.push_back(type(
      "can", "closed drink can with a recessed lid under its rim",
      "thesis [F] Fig. 7.1, object 7 (shape not described in the text; modelled as a closed can)",
      P{param("radius", 0.033, 0.020, 0.045, "outer radius"),
        param("height", 0.120, 0.060, 0.180, "height of the rim"),
        param("wall", 0.002, 0.0015, 0.004, "wall thickness"),
        param("rim_depth", 0.004, 0.002, 0.010, "how far the lid sits below the rim")},
      0.35, 0.8, {0.85, 0.10, 0.15, 1}, build_can));
  specs.push_back(type(
      "bowl", "small flared bowl whose opening takes two closed fingers",
      "thesis [F] Fig. 7.1, object 8 (an EGA 2 grasp, fingers opening inside it, succeeded)",
      P{param("radius", 0.055, 0.040, 0.080, "outer radius at the brim"),
        param("base_radius", 0.035, 0.020, 0.050, "outer radius at the foot"),
        param("height", 0.055, 0.030, 0.090, "height of the brim"),
        param("wall", 0.004, 0.002, 0.008, "wall thickness"),
        param("bottom", 0.005, 0.003, 0.012, "bottom thickness")},
      0.12, 0.8, {0.20, 0.60, 0.25, 1}, build_bowl));
  specs.push_back(type(
      "toolbox", "wide carrying case with a stepped lid, latches and a bar handle on top",
      "thesis [F] Fig. 7.1, object 9 (wide, many edges, few concavities, a handle; mostly too wide for EGA 1)",
      P{param("length", 0.200, 0.120, 0.300, "extent along X"),
        param("width", 0.110, 0.075, 0.160, "extent along Y (wider than the 68 mm opening)"),
        param("height", 0.080, 0.040, 0.140, "height of the lid top"),
        param("handle_height", 0.035, 0.025, 0.060, "height of the bar handle above the lid")},
      0.50, 0.8, {0.10, 0.55, 0.55, 1}, build_toolbox));
  specs.push_back(type(
      "plate", "plate with a flat bottom and a sloping rim",
      "thesis [F] Fig. 7.1, object 10 (a low object: the fingers closed above it)",
      P{param("radius", 0.110, 0.060, 0.150, "outer radius of the rim"),
        param("base_radius", 0.070, 0.035, 0.110, "radius of the flat bottom"),
        param("height", 0.020, 0.010, 0.040, "height of the rim"),
        param("thickness", 0.004, 0.002, 0.008, "thickness of bottom and rim")},
      0.25, 0.8, {0.92, 0.92, 0.88, 1}, build_plate));
  specs.push_back(type(
      "heavy_block", "solid block far too heavy for the gripper's 200 N grip",
      "thesis [F] Fig. 7.1, object 11 (good hypotheses, but the grip force cannot lift it; blue)",
      P{param("length", 0.100, 0.040, 0.200, "extent along X"),
        param("width", 0.055, 0.020, 0.065, "extent along Y (within the 68 mm opening)"),
        param("height", 0.050, 0.020, 0.120, "extent along Z")},
      60.0, 0.5, {0.10, 0.25, 0.80, 1}, build_heavy_block));
  specs.push_back(type(
      "thin_plate", "thin flat rectangular plate lying on the floor",
      "thesis [F] Fig. 7.1, object 12 (simple shape, thin edges the gripper cannot detect)",
      P{param("length", 0.150, 0.060, 0.250, "extent along X"),
        param("width", 0.060, 0.030, 0.150, "extent along Y"),
        param("thickness", 0.003, 0.001, 0.010, "thickness")},
      0.08, 0.8, {0.60, 0.40, 0.70, 1}, build_thin_plate));
  specs.push_back(type(
      "carton", "milk carton: square body, gable roof and fin",
      "thesis [F] Fig. 7.1, object 13 (parallel faces within the 58 mm EGA 1 limit; an EGA 1 grasp succeeded)",
      P{param("width", 0.055, 0.030, 0.065, "extent along X"),
        param("depth", 0.055, 0.030, 0.065, "extent along Y"),
        param("height", 0.150, 0.080, 0.250, "height to the top of the fin")},
      0.20, 0.8, {0.95, 0.95, 0.95, 1}, build_carton));
  specs.push_back(type(
      "vase", "open vessel narrowing towards the top, glazed (slippery)",
      "thesis [F] Fig. 7.1, object 14 (narrows towards the top and slips; shape, weight and material)",
      P{param("radius", 0.028, 0.015, 0.045, "outer radius at the top"),
        param("base_radius", 0.045, 0.030, 0.060, "outer radius at the foot"),
        param("height", 0.140, 0.080, 0.200, "height of the brim"),
        param("wall", 0.005, 0.003, 0.008, "wall thickness"),
        param("bottom", 0.010, 0.004, 0.020, "bottom thickness")},
      0.45, 0.35, {0.85, 0.80, 0.65, 1}, build_vase));
  specs.push_back(type(
      "glass", "drinking glass, slightly flared, thick bottom (opaque)", "generic",
      P{param("radius", 0.035, 0.025, 0.045, "outer radius at the brim"),
        param("base_radius", 0.028, 0.020, 0.045, "outer radius at the foot"),
        param("height", 0.110, 0.060, 0.160, "height of the brim"),
        param("wall", 0.003, 0.002, 0.005, "wall thickness"),
        param("bottom", 0.012, 0.004, 0.020, "bottom thickness")},
      0.20, 0.5, {0.55, 0.75, 0.90, 1}, build_glass));
  specs.push_back(type(
      "tin", "food tin open at the top", "generic",
      P{param("radius", 0.037, 0.025, 0.050, "outer radius"),
        param("height", 0.080, 0.040, 0.140, "height of the rim"),
        param("wall", 0.002, 0.0015, 0.004, "wall thickness"),
        param("bottom", 0.003, 0.002, 0.008, "bottom thickness")},
      0.08, 0.6, {0.70, 0.72, 0.75, 1}, build_tin));
  specs.push_back(type(
      "large_bowl", "wide salad bowl, wider than the gripper opening", "generic",
      P{param("radius", 0.080, 0.060, 0.120, "outer radius at the brim"),
        param("base_radius", 0.045, 0.030, 0.070, "outer radius at the foot"),
        param("height", 0.070, 0.040, 0.110, "height of the brim"),
        param("wall", 0.004, 0.002, 0.008, "wall thickness"),
        param("bottom", 0.006, 0.003, 0.012, "bottom thickness")},
      0.25, 0.8, {0.90, 0.45, 0.15, 1}, build_large_bowl));
  specs.push_back(type(
      "knife", "table knife lying flat: thick handle, thin blade",
      "generic (the cup/knife scene of paper [A], Table 1)",
      P{param("length", 0.220, 0.120, 0.300, "overall length along X"),
        param("blade_width", 0.020, 0.010, 0.035, "blade width"),
        param("handle_thickness", 0.014, 0.006, 0.025, "handle thickness")},
      0.06, 0.6, {0.75, 0.75, 0.78, 1}, build_knife));
  specs.push_back(type(
      "spoon", "spoon lying flat: ellipsoid bowl, flat handle", "generic",
      P{param("length", 0.170, 0.100, 0.250, "overall length along X"),
        param("bowl_length", 0.050, 0.030, 0.070, "length of the bowl"),
        param("bowl_width", 0.036, 0.020, 0.050, "width of the bowl"),
        param("handle_thickness", 0.003, 0.002, 0.012, "thickness of the flat handle (a wooden spoon's is thicker)")},
      0.03, 0.6, {0.70, 0.70, 0.74, 1}, build_spoon));
  specs.push_back(type(
      "weight_disc", "steel disc, a weight to fill a cup with", "[D] section III-C (\"filling the cup with metal items\")",
      P{param("radius", 0.020, 0.005, 0.040, "radius"), param("thickness", 0.005, 0.001, 0.030, "thickness")},
      0.05, 0.5, {0.55, 0.57, 0.60, 1}, build_weight_disc));
  specs.push_back(type(
      "elastic_cup", "thin plastic cup whose wall gives when squeezed, stiffer toward the bottom",
      "[D] section III-D, Fig. 8(c) (59 mm at the top, 57.5 mm at the bottom, footnote 2)",
      P{param("radius", 0.0295, 0.015, 0.045, "outer radius at the top"),
        param("base_radius", 0.02875, 0.015, 0.045, "outer radius at the bottom"),
        param("height", 0.070, 0.040, 0.150, "height (low enough for the PG70's 60 mm fingers to reach its bottom)"),
        param("wall", 0.002, 0.001, 0.005, "wall thickness"),
        param("rings", 12, 2, 24, "rows of wall pieces (a count; rows finer than the 10 mm element pitch)"),
        param("segments", 12, 6, 24, "wall pieces per row (a count)"),
        param("stiffness_top", 600, 50, 20000, "N/m: a piece's radial spring in the top row (estimate)"),
        param("stiffness_bottom", 3000, 50, 50000, "N/m: a piece's radial spring in the bottom row (estimate)"),
        param("wall_model", 1, 1, 2, "1: rigid pieces on radial springs; 2: a flex shell (model_flex_cup.hpp)"),
        param("shell_young", 1.5e9, 1e7, 1e11, "Pa: the shell's Young's modulus (polypropylene, docs/tactile.md)"),
        param("shell_poisson", 0.42, 0.01, 0.49, "the shell's Poisson's ratio (polypropylene)"),
        param("shell_thickness", 0.00035, 0.0001, 0.003, "m: the shell's thickness (estimate, docs/tactile.md)"),
        param("shell_density", 905, 100, 3000, "kg/m^3: the shell's density (polypropylene)")},
      0.02, 0.8, {0.92, 0.92, 0.95, 0.85}, build_elastic_cup_base));
  specs.push_back(type(
      "phone", "smartphone lying screen down: a slab with rounded corners and a camera bump",
      "issue 6 ([C] decomposition inputs: a phone-like object; sizes of a common 6 inch phone)",
      P{param("length", 0.115, 0.090, 0.170, "extent along X"),
        param("width", 0.060, 0.045, 0.085, "extent along Y"),
        param("thickness", 0.010, 0.006, 0.015, "slab thickness (without the camera bump)"),
        param("corner_radius", 0.008, 0.002, 0.015, "radius of the rounded corners (seen from above)"),
        param("bump_height", 0.0015, 0.0005, 0.004, "how far the camera block stands out of the back")},
      0.17, 0.6, {0.12, 0.12, 0.14, 1}, build_phone));
  specs.push_back(type(
      "laptop", "open laptop: base and lid slabs hinged at the base's back edge (rigid hinge)",
      "issue 6 ([C] decomposition inputs: a laptop-like object; sizes of a 14-15 inch laptop)",
      P{param("width", 0.330, 0.250, 0.400, "extent along X (base and lid)"),
        param("depth", 0.230, 0.170, 0.280, "base extent along Y (the lid is as long); the hinge at -Y"),
        param("base_thickness", 0.020, 0.012, 0.030, "base thickness"),
        param("lid_thickness", 0.006, 0.004, 0.010, "lid thickness"),
        param("lid_angle_deg", 105, 90, 130, "opening of the lid in degrees (90: upright; more leans it back)")},
      1.5, 0.6, {0.62, 0.63, 0.66, 1}, build_laptop));
  return specs;
}

}  // namespace oac::sim::object_parts
