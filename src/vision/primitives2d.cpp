#include "vision/primitives2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/numeric.hpp"
#include "vision/relations.hpp"

namespace oac::vision {

namespace {

// The filtered images of one extraction (CV_32F, image size).
struct Filtered {
  cv::Mat gx, gy, gxx, gxy, gyy;  // derivatives of the G_σ-smoothed grey image
  cv::Mat energy2;                // trace of the energy tensor: squared local energy
  cv::Mat txx, txy, tyy;          // the energy tensor smoothed over ρ
  double odd_scale = 0, even_scale = 0;
};

float bilinear(const cv::Mat& img, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = img.ptr<float>(y0);
  const float* r1 = img.ptr<float>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// RGB in [0, 1] at a sub-pixel position of a BGR CV_8UC3 image.
Colour bilinear_rgb(const cv::Mat& bgr, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const cv::Vec3b* r0 = bgr.ptr<cv::Vec3b>(y0);
  const cv::Vec3b* r1 = bgr.ptr<cv::Vec3b>(y0 + 1);
  const float w00 = (1 - fx) * (1 - fy), w01 = fx * (1 - fy), w10 = (1 - fx) * fy, w11 = fx * fy;
  Colour rgb;
  for (int c = 0; c < 3; ++c)
    rgb[2 - c] = (w00 * r0[x0][c] + w01 * r0[x0 + 1][c] + w10 * r1[x0][c] + w11 * r1[x0 + 1][c]) / 255.0f;
  return rgb;
}

// A pixel brighter than all eight of its neighbours, or darker than all of
// them, by more than `threshold` grey levels takes the median of its 3 x 3
// neighbourhood. No edge makes such a pixel: on a straight or curved edge,
// anti-aliased or not, each pixel's value lies between those of its
// neighbours across the edge. What does make one is a renderer's shadow-map
// speckle beside an edge (docs/vision.md, MuJoCo 4.2), or a sensor's impulse
// noise; at σ = 1.5 px one pixel 45 grey levels off beside a low-contrast edge
// moves the edge by a few tenths of a pixel, and on an edge a few degrees from
// the rows each tenth is a pixel of disparity. Every other pixel is left as it
// is, so images without such pixels are filtered exactly as before.
void replace_isolated_pixels(cv::Mat& grey8, double threshold) {
  const cv::Mat ring = (cv::Mat_<std::uint8_t>(3, 3) << 1, 1, 1, 1, 0, 1, 1, 1, 1);
  cv::Mat highest, lowest, median;
  cv::dilate(grey8, highest, ring, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::erode(grey8, lowest, ring, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::medianBlur(grey8, median, 3);
  for (int y = 0; y < grey8.rows; ++y) {
    std::uint8_t* g = grey8.ptr<std::uint8_t>(y);
    const std::uint8_t* hi = highest.ptr<std::uint8_t>(y);
    const std::uint8_t* lo = lowest.ptr<std::uint8_t>(y);
    const std::uint8_t* med = median.ptr<std::uint8_t>(y);
    for (int x = 0; x < grey8.cols; ++x)
      if (g[x] > hi[x] + threshold || g[x] + threshold < lo[x]) g[x] = med[x];
  }
}

Filtered filter(const cv::Mat& bgr, const PrimitiveParams& p) {
  cv::Mat grey8, grey, smooth;
  cv::cvtColor(bgr, grey8, cv::COLOR_BGR2GRAY);
  if (p.isolated_pixel_threshold > 0) replace_isolated_pixels(grey8, p.isolated_pixel_threshold);
  grey8.convertTo(grey, CV_32F);
  cv::GaussianBlur(grey, smooth, cv::Size(0, 0), p.sigma_px, p.sigma_px, cv::BORDER_REPLICATE);

  Filtered f;
  f.odd_scale = p.sigma_px * std::sqrt(2 * kPi);
  f.even_scale = f.odd_scale * p.sigma_px / std::sqrt(2.0);
  const float so2 = static_cast<float>(f.odd_scale * f.odd_scale);
  const float se2 = static_cast<float>(f.even_scale * f.even_scale);
  const int w = bgr.cols, h = bgr.rows;
  for (cv::Mat* m : {&f.gx, &f.gy, &f.gxx, &f.gxy, &f.gyy, &f.energy2, &f.txx, &f.txy, &f.tyy})
    *m = cv::Mat::zeros(h, w, CV_32F);
  // Central differences of the smoothed image: Gaussian derivatives at scale
  // σ, to the accuracy the 3-tap stencils give at σ >= 1.
  for (int y = 1; y < h - 1; ++y) {
    const float* up = smooth.ptr<float>(y - 1);
    const float* mid = smooth.ptr<float>(y);
    const float* down = smooth.ptr<float>(y + 1);
    float* gx = f.gx.ptr<float>(y);
    float* gy = f.gy.ptr<float>(y);
    float* gxx = f.gxx.ptr<float>(y);
    float* gxy = f.gxy.ptr<float>(y);
    float* gyy = f.gyy.ptr<float>(y);
    float* e2 = f.energy2.ptr<float>(y);
    float* txx = f.txx.ptr<float>(y);
    float* txy = f.txy.ptr<float>(y);
    float* tyy = f.tyy.ptr<float>(y);
    for (int x = 1; x < w - 1; ++x) {
      const float dx = 0.5f * (mid[x + 1] - mid[x - 1]);
      const float dy = 0.5f * (down[x] - up[x]);
      const float dxx = mid[x + 1] - 2 * mid[x] + mid[x - 1];
      const float dyy = down[x] - 2 * mid[x] + up[x];
      const float dxy = 0.25f * (down[x + 1] - down[x - 1] - up[x + 1] + up[x - 1]);
      gx[x] = dx;
      gy[x] = dy;
      gxx[x] = dxx;
      gxy[x] = dxy;
      gyy[x] = dyy;
      // T = S_o² ∇f∇fᵀ + S_e² H Hᵀ (header).
      txx[x] = so2 * dx * dx + se2 * (dxx * dxx + dxy * dxy);
      tyy[x] = so2 * dy * dy + se2 * (dxy * dxy + dyy * dyy);
      txy[x] = so2 * dx * dy + se2 * dxy * (dxx + dyy);
      e2[x] = txx[x] + tyy[x];
    }
  }
  if (p.tensor_sigma_px > 0) {
    for (cv::Mat* m : {&f.txx, &f.txy, &f.tyy})
      cv::GaussianBlur(*m, *m, cv::Size(0, 0), p.tensor_sigma_px, p.tensor_sigma_px, cv::BORDER_REPLICATE);
  }
  return f;
}

// Unit normal (principal eigenvector of the smoothed energy tensor) and the
// coherence at a pixel.
struct NormalAndCoherence {
  double nx, ny, coherence;
};

NormalAndCoherence tensor_normal(double a, double b, double c) {
  const double trace = a + c;
  const double spread = std::sqrt((a - c) * (a - c) + 4 * b * b);
  const double phi = 0.5 * std::atan2(2 * b, a - c);
  return {std::cos(phi), std::sin(phi), trace > 0 ? spread / trace : 0.0};
}

// Offset (in units of the step) of the vertex of the parabola through
// (-1, minus), (0, centre), (1, plus); 0 when the three are not a maximum.
double parabola_peak(double minus, double centre, double plus) {
  const double curvature = minus - 2 * centre + plus;
  if (curvature >= 0) return 0;
  return std::clamp(0.5 * (minus - plus) / curvature, -1.0, 1.0);
}

// Accepted primitives in cells of side `cell` for the spacing test.
class SpacingGrid {
 public:
  SpacingGrid(int width, int height, double cell)
      : cell_(cell), nx_(static_cast<int>(width / cell) + 1), ny_(static_cast<int>(height / cell) + 1),
        cells_(static_cast<std::size_t>(nx_) * ny_) {}

  // A candidate at q is taken by an accepted primitive p when it is within
  // `spacing` of p and either lies on p's edge line (|d · n_p| < across) or is
  // closer than `min_separation` whatever its direction. Parallel edges a few
  // pixels apart thus keep their own primitives.
  bool taken(const std::vector<Primitive2D>& prims, const cv::Point2d& q, double spacing, double across,
             double min_separation) const {
    const int cx = static_cast<int>(q.x / cell_), cy = static_cast<int>(q.y / cell_);
    for (int yy = std::max(0, cy - 1); yy <= std::min(ny_ - 1, cy + 1); ++yy)
      for (int xx = std::max(0, cx - 1); xx <= std::min(nx_ - 1, cx + 1); ++xx)
        for (int k : cells_[static_cast<std::size_t>(yy) * nx_ + xx]) {
          const Primitive2D& a = prims[static_cast<std::size_t>(k)];
          const cv::Point2d d = q - a.position;
          const double dist2 = d.dot(d);
          if (dist2 >= spacing * spacing) continue;
          if (dist2 < min_separation * min_separation) return true;
          if (std::abs(d.dot(left_normal(a.orientation))) < across) return true;
        }
    return false;
  }

  void add(const cv::Point2d& q, int index) {
    const int cx = std::clamp(static_cast<int>(q.x / cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>(q.y / cell_), 0, ny_ - 1);
    cells_[static_cast<std::size_t>(cy) * nx_ + cx].push_back(index);
  }

 private:
  double cell_;
  int nx_, ny_;
  std::vector<std::vector<int>> cells_;
};

// Distances (px) of the spacing test besides spacing_px itself: candidates
// within `kAcrossPx` of an accepted primitive's line belong to its edge (the
// energy ridge after non-maximum suppression is at most 2 px thick).
constexpr double kAcrossPx = 1.5;
constexpr double kMinSeparationPx = 2.0;

}  // namespace

std::vector<Primitive2D> extract_primitives(const cv::Mat& bgr, const PrimitiveParams& p) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("extract_primitives: need a BGR CV_8UC3 image");
  const int w = bgr.cols, h = bgr.rows;
  const Filtered f = filter(bgr, p);

  // Candidates must keep the refinement's samples (±2 px along the normal),
  // the colour samples and the filters' support inside the image.
  const int border = static_cast<int>(std::ceil(std::max(3 * p.sigma_px, p.colour_offset_px + p.colour_half_length_px))) + 3;
  if (w <= 2 * border || h <= 2 * border) return {};

  // Non-maximum suppression of the energy across the edge, the energy
  // threshold and the intrinsic-dimensionality (coherence) test.
  const float threshold2 = static_cast<float>(p.energy_threshold * p.energy_threshold);
  cv::Mat candidate = cv::Mat::zeros(h, w, CV_8U);
  for (int y = border; y < h - border; ++y) {
    const float* e2 = f.energy2.ptr<float>(y);
    const float* txx = f.txx.ptr<float>(y);
    const float* txy = f.txy.ptr<float>(y);
    const float* tyy = f.tyy.ptr<float>(y);
    std::uint8_t* out = candidate.ptr<std::uint8_t>(y);
    for (int x = border; x < w - border; ++x) {
      if (e2[x] <= threshold2) continue;
      const NormalAndCoherence nc = tensor_normal(txx[x], txy[x], tyy[x]);
      if (nc.coherence < p.min_coherence) continue;
      const float ahead = bilinear(f.energy2, x + nc.nx, y + nc.ny);
      const float behind = bilinear(f.energy2, x - nc.nx, y - nc.ny);
      if (e2[x] > ahead && e2[x] >= behind) out[x] = 1;
    }
  }

  // The primitive at a candidate pixel: sub-pixel energy maximum along the
  // normal (two parabola steps, the second centred on the first's estimate,
  // which removes most of the bilinear interpolation's bias), then the
  // modalities there.
  auto make_primitive = [&](int x, int y) {
    const NormalAndCoherence nc = tensor_normal(f.txx.at<float>(y, x), f.txy.at<float>(y, x), f.tyy.at<float>(y, x));
    cv::Point2d pos(x, y);
    const cv::Point2d n(nc.nx, nc.ny);
    for (int step = 0; step < 2; ++step) {
      const double minus = std::sqrt(bilinear(f.energy2, pos.x - n.x, pos.y - n.y));
      const double centre = std::sqrt(bilinear(f.energy2, pos.x, pos.y));
      const double plus = std::sqrt(bilinear(f.energy2, pos.x + n.x, pos.y + n.y));
      const double offset = parabola_peak(minus, centre, plus);
      pos += offset * n;
      if (std::abs(offset) < 0.01) break;
    }
    // Keep the refined position near its pixel (a flat ridge may drift).
    pos.x = std::clamp(pos.x, x - 1.0, x + 1.0);
    pos.y = std::clamp(pos.y, y - 1.0, y + 1.0);

    Primitive2D prim;
    prim.position = pos;
    const NormalAndCoherence at = tensor_normal(bilinear(f.txx, pos.x, pos.y), bilinear(f.txy, pos.x, pos.y),
                                                bilinear(f.tyy, pos.x, pos.y));
    double theta = std::atan2(at.ny, at.nx) + kPi / 2;  // t ⟂ n
    theta = std::fmod(theta, kPi);
    if (theta < 0) theta += kPi;
    if (theta >= kPi) theta -= kPi;
    prim.orientation = theta;
    const cv::Point2d t(std::cos(theta), std::sin(theta));
    const cv::Point2d nl = left_normal(theta);

    const double gx = bilinear(f.gx, pos.x, pos.y), gy = bilinear(f.gy, pos.x, pos.y);
    const double gxx = bilinear(f.gxx, pos.x, pos.y), gxy = bilinear(f.gxy, pos.x, pos.y),
                 gyy = bilinear(f.gyy, pos.x, pos.y);
    const double odd = f.odd_scale * (gx * nl.x + gy * nl.y);
    const double even = -f.even_scale * (nl.x * nl.x * gxx + 2 * nl.x * nl.y * gxy + nl.y * nl.y * gyy);
    prim.phase = std::atan2(odd, even);
    prim.magnitude = std::hypot(odd, even);

    // Side colours from the unfiltered image, a few samples along the edge.
    const double hl = p.colour_half_length_px;
    const double offsets[3] = {-hl, 0, hl};
    Colour left{0, 0, 0}, middle{0, 0, 0}, right{0, 0, 0};
    for (double s : offsets) {
      const cv::Point2d c = pos + s * t;
      const cv::Point2d l = c + p.colour_offset_px * nl, r = c - p.colour_offset_px * nl;
      left += bilinear_rgb(bgr, l.x, l.y);
      middle += bilinear_rgb(bgr, c.x, c.y);
      right += bilinear_rgb(bgr, r.x, r.y);
    }
    prim.colour_left = left / 3.0f;
    prim.colour_middle = middle / 3.0f;
    prim.colour_right = right / 3.0f;
    return prim;
  };

  // Sparse selection: walk each 8-connected chain of candidates depth first
  // from its first pixel in raster order, so that consecutive visits follow
  // the edge, and accept a candidate when no accepted primitive of its edge
  // lies within spacing_px ([A] §4: about 5 px apart along the edge).
  std::vector<Primitive2D> prims;
  SpacingGrid grid(w, h, std::max(1.0, p.spacing_px));
  std::vector<cv::Point> stack;
  for (int y0 = border; y0 < h - border; ++y0) {
    std::uint8_t* row = candidate.ptr<std::uint8_t>(y0);
    for (int x0 = border; x0 < w - border; ++x0) {
      if (row[x0] != 1) continue;
      row[x0] = 2;  // visited
      stack.assign(1, cv::Point(x0, y0));
      while (!stack.empty()) {
        const cv::Point q = stack.back();
        stack.pop_back();
        Primitive2D prim = make_primitive(q.x, q.y);
        if (!grid.taken(prims, prim.position, p.spacing_px, kAcrossPx, kMinSeparationPx)) {
          grid.add(prim.position, static_cast<int>(prims.size()));
          prims.push_back(prim);
        }
        for (int dy = -1; dy <= 1; ++dy) {
          std::uint8_t* r = candidate.ptr<std::uint8_t>(q.y + dy);
          for (int dx = -1; dx <= 1; ++dx)
            if (r[q.x + dx] == 1) {
              r[q.x + dx] = 2;
              stack.emplace_back(q.x + dx, q.y + dy);
            }
        }
      }
    }
  }
  return prims;
}

Links link_primitives(const std::vector<Primitive2D>& prims, const LinkParams& p) {
  const int n = static_cast<int>(prims.size());
  Links links(static_cast<std::size_t>(n));
  if (n == 0) return links;

  // Spatial grid (cells of side max_distance_px) in compressed rows: each
  // primitive's neighbours are in its own and the 8 adjacent cells.
  double min_x = prims[0].position.x, min_y = prims[0].position.y, max_x = min_x, max_y = min_y;
  for (const auto& a : prims) {
    min_x = std::min(min_x, a.position.x);
    min_y = std::min(min_y, a.position.y);
    max_x = std::max(max_x, a.position.x);
    max_y = std::max(max_y, a.position.y);
  }
  const double cell = std::max(1e-6, p.max_distance_px);
  const int gw = static_cast<int>((max_x - min_x) / cell) + 1, gh = static_cast<int>((max_y - min_y) / cell) + 1;
  auto cell_of = [&](const cv::Point2d& q) {
    const int cx = std::clamp(static_cast<int>((q.x - min_x) / cell), 0, gw - 1);
    const int cy = std::clamp(static_cast<int>((q.y - min_y) / cell), 0, gh - 1);
    return std::pair{cx, cy};
  };
  std::vector<int> start(static_cast<std::size_t>(gw) * gh + 1, 0), members(static_cast<std::size_t>(n));
  std::vector<int> cell_index(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto [cx, cy] = cell_of(prims[static_cast<std::size_t>(i)].position);
    cell_index[static_cast<std::size_t>(i)] = cy * gw + cx;
    ++start[static_cast<std::size_t>(cy * gw + cx) + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) members[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_index[static_cast<std::size_t>(i)])]++)] = i;
  }

  const double max_d2 = p.max_distance_px * p.max_distance_px;
  const double colour_limit = p.max_colour_distance * std::sqrt(3.0);
  auto continues = [&](const Primitive2D& a, const Primitive2D& b) {
    // Good continuation: collinear, or co-circular with bounded curvature.
    if (collinearity(a, b) >= p.min_collinearity) return true;
    const cv::Point2d v = b.position - a.position;
    const double alpha_a = line_angle(a.orientation, v), alpha_b = line_angle(b.orientation, v);
    return std::abs(alpha_a + alpha_b) / 2 <= p.max_cocircular_asymmetry &&
           std::max(std::abs(alpha_a), std::abs(alpha_b)) <= p.max_cocircular_angle;
  };
  auto similar = [&](const Primitive2D& a, const Primitive2D& b) {
    // Align b's direction with a's: a flip of t swaps b's sides and negates
    // its phase (n_left flips, so the odd part changes sign).
    const bool same_direction = std::cos(a.orientation - b.orientation) >= 0;
    const Colour& bl = same_direction ? b.colour_left : b.colour_right;
    const Colour& br = same_direction ? b.colour_right : b.colour_left;
    if (cv::norm(a.colour_left - bl) > colour_limit || cv::norm(a.colour_right - br) > colour_limit) return false;
    const double phase_b = same_direction ? b.phase : -b.phase;
    return std::abs(std::remainder(a.phase - phase_b, 2 * kPi)) <= p.max_phase_difference;
  };

  for (int i = 0; i < n; ++i) {
    const Primitive2D& a = prims[static_cast<std::size_t>(i)];
    const cv::Point2d t(std::cos(a.orientation), std::sin(a.orientation));
    int best[2] = {-1, -1};  // ahead, behind
    double best_d2[2] = {max_d2, max_d2};
    const int ci = cell_index[static_cast<std::size_t>(i)];
    const int cx = ci % gw, cy = ci / gw;
    for (int yy = std::max(0, cy - 1); yy <= std::min(gh - 1, cy + 1); ++yy)
      for (int xx = std::max(0, cx - 1); xx <= std::min(gw - 1, cx + 1); ++xx) {
        const std::size_t c = static_cast<std::size_t>(yy) * gw + xx;
        for (int m = start[c]; m < start[c + 1]; ++m) {
          const int j = members[static_cast<std::size_t>(m)];
          if (j == i) continue;
          const Primitive2D& b = prims[static_cast<std::size_t>(j)];
          const cv::Point2d v = b.position - a.position;
          const double d2 = v.dot(v);
          if (d2 == 0 || d2 > max_d2) continue;
          const int side = v.dot(t) >= 0 ? 0 : 1;
          // Ties go to the lower index, so the result does not depend on the
          // grid's visiting order.
          if (d2 > best_d2[side] || (d2 == best_d2[side] && best[side] >= 0 && j > best[side])) continue;
          if (!continues(a, b) || !similar(a, b)) continue;
          best[side] = j;
          best_d2[side] = d2;
        }
      }
    for (int j : best)
      if (j >= 0) {
        links[static_cast<std::size_t>(i)].push_back(j);
        links[static_cast<std::size_t>(j)].push_back(i);
      }
  }
  for (auto& l : links) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return links;
}

}  // namespace oac::vision
