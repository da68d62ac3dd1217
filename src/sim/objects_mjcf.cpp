// The MJCF text of an object instance, from its parts: the <body> with its
// geoms and masses, the <asset> meshes of its smooth rings, and the elastic
// cup's sprung wall.
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/numeric.hpp"
#include "sim/objects_parts.hpp"

namespace oac::sim::object_parts {
namespace {

void append_number(std::string& out, double v, int precision) {
  if (std::abs(v) < 1e-13) v = 0;  // no "-0" or "1e-17" from rotated zeros
  char buf[40];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  (void)ec;
  out.append(buf, end);
}

template <size_t N>
void append_numbers(std::string& out, const std::array<double, N>& v, size_t count, int precision = 10) {
  for (size_t i = 0; i < count; ++i) {
    if (i) out += ' ';
    append_number(out, v[i], precision);
  }
}

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::box: return "box";
    case Shape::cylinder: return "cylinder";
    case Shape::capsule: return "capsule";
    case Shape::sphere: return "sphere";
    case Shape::ellipsoid: return "ellipsoid";
  }
  return "box";
}

size_t size_count(Shape s) {
  switch (s) {
    case Shape::box: return 3;
    case Shape::cylinder: return 2;
    case Shape::capsule: return 2;
    case Shape::sphere: return 1;
    case Shape::ellipsoid: return 3;
  }
  return 3;
}

// The closed mesh of a smooth ring (outer and inner face, top and bottom
// annulus), vertices in the body frame, faces counter-clockwise seen from
// outside. Each face set has its own vertices so MuJoCo does not smooth the
// normals across the brim's edge.
std::string ring_mesh_mjcf(const std::string& name, const Part::Ring& r) {
  const int n = kVisualRingSegments;
  std::vector<Vec3> v;
  auto at = [](double radius, double theta, double z) { return Vec3{radius * std::cos(theta), radius * std::sin(theta), z}; };
  // Four rings of 2n vertices: outer face (bottom, top), inner face, top annulus, bottom annulus.
  const double ob = r.r_bottom, ot = r.r_top, ib = r.r_bottom - r.wall, it = r.r_top - r.wall;
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    v.push_back(at(ob, th, r.z0)); v.push_back(at(ot, th, r.z1));   // outer: 4i, 4i+1 (block 0)
  }
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    v.push_back(at(ib, th, r.z0)); v.push_back(at(it, th, r.z1));   // inner (block 1)
  }
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    v.push_back(at(ot, th, r.z1)); v.push_back(at(it, th, r.z1));   // top (block 2)
  }
  for (int i = 0; i < n; ++i) {
    const double th = 2 * kPi * i / n;
    v.push_back(at(ob, th, r.z0)); v.push_back(at(ib, th, r.z0));   // bottom (block 3)
  }
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    auto idx = [&](int block, int k, int which) { return block * 2 * n + 2 * k + which; };
    // Outer face, normal outwards: (bottom i, bottom j, top j), (bottom i, top j, top i).
    f.push_back({idx(0, i, 0), idx(0, j, 0), idx(0, j, 1)});
    f.push_back({idx(0, i, 0), idx(0, j, 1), idx(0, i, 1)});
    // Inner face, normal towards the axis: the opposite winding.
    f.push_back({idx(1, i, 0), idx(1, j, 1), idx(1, j, 0)});
    f.push_back({idx(1, i, 0), idx(1, i, 1), idx(1, j, 1)});
    // Top annulus, normal up: (outer i, outer j, inner j), (outer i, inner j, inner i).
    f.push_back({idx(2, i, 0), idx(2, j, 0), idx(2, j, 1)});
    f.push_back({idx(2, i, 0), idx(2, j, 1), idx(2, i, 1)});
    // Bottom annulus, normal down.
    f.push_back({idx(3, i, 0), idx(3, j, 1), idx(3, j, 0)});
    f.push_back({idx(3, i, 0), idx(3, i, 1), idx(3, j, 1)});
  }
  std::string out = "  <mesh name=\"" + name + "\" vertex=\"";
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k) out += ' ';
    append_numbers(out, v[k], 3, 7);
  }
  out += "\" face=\"";
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (k) out += ' ';
    out += std::to_string(f[k][0]) + ' ' + std::to_string(f[k][1]) + ' ' + std::to_string(f[k][2]);
  }
  out += "\"/>\n";
  return out;
}

}  // namespace

std::string body_mjcf(const ObjectInstance& inst, const std::vector<Part>& parts) {
  if (!(inst.mass > 0)) throw std::invalid_argument("object '" + inst.name + "': mass must be > 0");
  double total_weight = 0;
  for (const auto& p : parts) total_weight += p.mass_weight;

  const std::string prefix = "obj_" + inst.name;
  std::string out;
  out.reserve(256 * parts.size());
  out += "<body name=\"" + prefix + "\" pos=\"";
  append_numbers(out, inst.pose.pos, 3);
  out += "\" quat=\"";
  append_numbers(out, inst.pose.quat, 4);
  out += "\">\n";
  if (!inst.fixed) out += "  <freejoint name=\"" + prefix + "_joint\"/>\n";

  size_t last_solid = 0;
  for (size_t i = 0; i < parts.size(); ++i)
    if (!parts[i].visual_ring) last_solid = i;
  double assigned = 0;
  for (size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    if (p.visual_ring) {
      out += "  <geom name=\"" + prefix + "_" + p.name + "\" class=\"object\" type=\"mesh\" mesh=\"" + prefix + "_" +
             p.name + "\" contype=\"0\" conaffinity=\"0\" mass=\"0\" rgba=\"";
      append_numbers(out, p.rgba.value_or(inst.rgba), 4, 6);
      out += "\"/>\n";
      continue;
    }
    // The last solid part takes the remainder so the parsed masses sum to inst.mass.
    const double mass = i != last_solid ? inst.mass * p.mass_weight / total_weight : inst.mass - assigned;
    assigned += mass;
    out += "  <geom name=\"" + prefix + "_" + p.name + "\" class=\"object\" type=\"";
    out += shape_name(p.shape);
    out += "\" size=\"";
    append_numbers(out, p.size, size_count(p.shape));
    out += "\" pos=\"";
    append_numbers(out, p.pos, 3);
    if (p.quat != kIdentity) {
      out += "\" quat=\"";
      append_numbers(out, p.quat, 4);
    }
    if (p.group >= 0) out += "\" group=\"" + std::to_string(p.group);
    out += "\" mass=\"";
    append_number(out, mass, 17);
    out += "\" friction=\"";
    append_number(out, inst.friction, 10);
    out += " 0.01 0.0005\" rgba=\"";
    append_numbers(out, p.rgba.value_or(inst.rgba), 4, 6);
    out += "\"/>\n";
  }
  out += "</body>\n";
  return out;
}

// The <asset> entries an instance's geoms refer to (its smooth rings' meshes).
std::string assets_mjcf(const ObjectInstance& inst, const std::vector<Part>& parts) {
  std::string out;
  for (const auto& p : parts)
    if (p.visual_ring) out += ring_mesh_mjcf("obj_" + inst.name + "_" + p.name, *p.visual_ring);
  return out;
}

// The wall of the elastic cup: `rings` rows of `segments` wall pieces, each
// on a radial slide joint with a spring whose stiffness falls linearly from
// the bottom row to the top ([D] §III-D: "more rigid close to the cup
// bottom"; MuJoCo 2.2.2 has no shell elements, docs/tactile.md). The pieces
// do not touch each other (contype 2, conaffinity 1), only what presses them.
std::string elastic_cup_wall(const ObjectInstance& inst, const Sizes& s, double wall_mass) {
  const int rings = static_cast<int>(std::lround(s("rings")));
  const int segments = static_cast<int>(std::lround(s("segments")));
  const double h = s("height"), r_top = s("radius"), r_bottom = s("base_radius"), t = s("wall");
  const double k_top = s("stiffness_top"), k_bottom = s("stiffness_bottom");
  const double row = (h - 0.004) / rings;
  const double piece_mass = wall_mass / (rings * segments);
  std::string out;
  char buf[1024];
  for (int i = 0; i < rings; ++i) {
    const double z = 0.004 + (i + 0.5) * row;
    const double radius = r_bottom + (r_top - r_bottom) * z / h - t / 2;
    const double k = k_bottom + (k_top - k_bottom) * (i + 0.5) / rings;
    // A piece weighs a fraction of a gram: alone on its spring it would ring
    // at a period of a few time steps. The joint's armature (a numerical
    // mass along the slide) slows it to about 20 steps, and the damping is
    // critical for that (a plastic wall does not ring).
    const double armature = 0.02;
    const double damping = 2.0 * std::sqrt(k * (piece_mass + armature));
    const double half_arc = 0.47 * 2 * kPi * radius / segments;
    for (int j = 0; j < segments; ++j) {
      const double a = 2 * kPi * (j + 0.5) / segments;
      const std::string name = "obj_" + inst.name + "_wall_" + std::to_string(i) + "_" + std::to_string(j);
      std::snprintf(buf, sizeof buf,
                    "  <body name=\"%s\" pos=\"%.9g %.9g %.9g\" quat=\"%.9g 0 0 %.9g\">\n"
                    "    <joint name=\"%s\" type=\"slide\" axis=\"1 0 0\" stiffness=\"%.9g\" damping=\"%.9g\""
                    " limited=\"true\" range=\"-0.02 0.003\" armature=\"%.9g\"/>\n"
                    "    <geom name=\"%s\" class=\"object\" type=\"box\" size=\"%.9g %.9g %.9g\" mass=\"%.9g\""
                    " friction=\"%.9g 0.01 0.0005\" contype=\"2\" conaffinity=\"1\" rgba=\"%.3g %.3g %.3g %.3g\"/>\n"
                    "  </body>\n",
                    name.c_str(), radius * std::cos(a), radius * std::sin(a), z, std::cos(a / 2), std::sin(a / 2),
                    name.c_str(), k, damping, armature, name.c_str(), t / 2, half_arc, 0.48 * row, piece_mass, inst.friction,
                    inst.rgba[0], inst.rgba[1], inst.rgba[2], inst.rgba[3]);
      out += buf;
    }
  }
  return out;
}

}  // namespace oac::sim::object_parts
