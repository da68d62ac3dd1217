#pragma once
// Elementary grasping actions (EGAs): grasp hypotheses from pairs of 3D edge
// primitives, in the two definitions of the source.
//
// - popovic2008 (default; the one the real robot ran): thesis §5.1 EGA1-4 from
//   a parent pair (the middle primitives of two similar contours, thesis
//   §5.2), common plane with switch factor, normal chosen by the camera ray.
// - aarno2007: [A] §5-6 EGA1-5, 8 grasps per co-planar primitive pair, with
//   [A] §8's grouping.
//
// TCP depth: the thesis puts P_TCP at the primitive, and its TCP lies 18 mm
// inside the finger ends (thesis §7), so the fingers reach 18 mm past the
// edge. Our TCP site is the same (robot/kinematics.hpp default_tool,
// mjcf/grippers/pg70.xml: 18 mm inside the 60 mm fingers), so the mapping is
// the identity; `tcp_depth_offset` moves the TCP further along Z_TCP
// (positive: deeper) where a scenario wants it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/choices.hpp"
#include "grasp/hypothesis.hpp"
#include "vision/contours.hpp"
#include "vision/primitives.hpp"

namespace oac::grasp {

enum class EgaDefinition { popovic2008, aarno2007 };
inline constexpr std::array<Choice<EgaDefinition>, 2> kEgaDefinitionNames{
    {{"popovic2008", EgaDefinition::popovic2008}, {"aarno2007", EgaDefinition::aarno2007}}};
const char* to_string(EgaDefinition d);

// An axis-aligned box in the robot base frame.
struct RegionOfInterest {
  // Thesis §7: X[250, 1000] Y[-1000, 1000] Z[-228, 500] mm of the robot frame.
  // X and Y are used as they are (as random_grasps.hpp does for the random
  // box): x >= 0.25 drops the robot base and the storage box at x = 0.05.
  // Z: the thesis does not say where its floor was; -228 mm is there to drop
  // the floor's own edges. Our floor lies at z = -0.25 (sim::CellLayout, an
  // estimate), where -228 mm would also drop the rim of the plate (20 mm),
  // which the thesis did grasp ([A] §9, thesis Table 7.12). We keep the
  // intent: 10 mm above our floor, above the reconstruction noise of edges
  // lying on it (docs/vision.md).
  Eigen::Vector3d min{0.250, -1.000, -0.240};
  Eigen::Vector3d max{1.000, 1.000, 0.500};
  bool contains(const Eigen::Vector3d& p) const;
};

// The PG70 of this cell (robot/rx60.hpp: 2 x 34 mm jaw travel, 20 mm fingers).
inline constexpr double kMaxOpening = 0.068;  // m
inline constexpr double kFingerWidth = 0.020; // m, thesis §5.2

// --- popovic2008: thesis §5.1 ------------------------------------------------

struct PopovicEgaParams {
  // Eq. 5.5: |Θ · D| < C for EGA1/2. The thesis only says 0 < C < 1; 0.25
  // accepts primitives within about 14.5 deg of perpendicular to D.
  double orthogonality_c = 0.25;
  // Thesis §5.2 distance limits on d_p (m).
  double ega1_min_distance = 0.005, ega1_max_distance = 0.058;
  double ega2_min_distance = 0.050, ega2_max_distance = 0.108;
  double ega3_min_distance = 0.030;
  double ega4_min_distance = 0.005;
  double max_opening = kMaxOpening;  // d_max
  double min_opening = 0.0;          // d_min, EGA2's initial opening (eq. 5.4)
  double finger_width = kFingerWidth;  // ft of eq. 5.7
  // EGA1's initial opening d, d_p < d <= d_max (eq. 5.3): d_max, the widest
  // approach clearance (the thesis fixes only the bounds).
  double ega1_opening = kMaxOpening;
  // EGA4's constant opening (eq. 5.8). The thesis gives no number and says
  // "approaching the grasp is easiest when gripper has maximum opening".
  double ega4_opening = kMaxOpening;
  double tcp_depth_offset = 0.0;  // m along Z_TCP, see the file comment
};

// The shared quantities of thesis §5.1 for a primitive pair {Π_i, Π_j}.
struct CommonPlane {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // D, unit, from Λ_i to Λ_j (eq. 5.1)
  Eigen::Vector3d n_i = Eigen::Vector3d::Zero(), n_j = Eigen::Vector3d::Zero();  // Θ x D (eq. 5.1, unnormalised)
  double switch_factor = 1;                              // sw of eq. 5.2
  Eigen::Vector3d position = Eigen::Vector3d::Zero();    // P_p, the midpoint
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();     // n_p, unit, n_p · (P_p - camera) < 0
  double distance = 0;                                   // d_p, m
};

// Eqs. 5.1-5.2 with the normal direction chosen by the camera ray (thesis
// §5.1 "Choosing normal direction": n · r < 0, r from the camera centre to
// P_p). As in eq. 5.2, n_i and n_j are summed unnormalised: |n| = sin of the
// angle between Θ and D, so a primitive nearly along D (whose plane is
// ill-defined) weighs little. nullopt when the primitives coincide or
// |n_i + sw n_j| < 1e-6 (both along D: no plane).
std::optional<CommonPlane> common_plane(const vision::Primitive3D& pi, const vision::Primitive3D& pj,
                                        const Eigen::Vector3d& camera_centre);

// Eq. 5.6: the normalised projection of `a` onto the plane of unit normal
// `n`; nullopt when `a` is (nearly) parallel to `n`.
std::optional<Eigen::Vector3d> project_to_plane(const Eigen::Vector3d& a, const Eigen::Vector3d& n);

// One hypothesis with its provenance.
struct EgaHypothesis {
  GraspHypothesis grasp;
  int ega_type = 0;              // 1..4 (popovic2008), 1..5 (aarno2007); grasp.label is "EGA<type>"
  EgaDefinition definition = EgaDefinition::popovic2008;
  int primitive_i = -1, primitive_j = -1;  // the pair (indices into scene.primitives), -1 if not from a scene
  int primitive_at = -1;         // the primitive the TCP sits at (EGA3/4 thesis, [A] EGA1/3/4), else -1
  int contour_i = -1, contour_j = -1;      // popovic2008 pipeline: the parent contours
};

// Thesis eqs. 5.3-5.8 and the §5.2 conditions for one parent pair: up to 6
// hypotheses, in the order EGA1, EGA2, EGA3(i), EGA3(j), EGA4(i), EGA4(j).
// Frames: EGA1/2: Z = -n_p, X = D, Y = Z x X; EGA3: Z = -n_p, Y = Θ̂_p, X =
// Y x Z; EGA4: X = ±n_p, Y = Θ̂_p, Z = X x Y with the sign that makes Z point
// to the other primitive (Z · D > 0 at Π_i, < 0 at Π_j). Types: EGA2 opening,
// others closing. pinch: EGA3 only (it holds one wall; thesis EGA1 holds the
// whole object at d_p up to 58 mm, which R_ft's Δ_min would call a failure).
// Scores are verticality. primitive_i/j are set to index_i/index_j (the
// pair's indices in the scene, if any) and primitive_at to one of them.
std::vector<EgaHypothesis> popovic_egas(const vision::Primitive3D& pi, const vision::Primitive3D& pj,
                                        const Eigen::Vector3d& camera_centre, const PopovicEgaParams& p = {},
                                        int index_i = 0, int index_j = 1);

// --- aarno2007: [A] §5-6 -----------------------------------------------------

// [A] §5: EGA(x, y, z, γ, β, α, δ): the gripper "center" p = (x, y, z) and
// roll γ, pitch β, yaw α of the gripper frame whose Z is the approach
// direction n and whose Y is a (the normal of the plane the fingers move in,
// [A] Fig. 6), R = Rz(α) Ry(β) Rx(γ); δ the initial opening.
struct AarnoEga {
  int type = 1;  // 1..5
  double x = 0, y = 0, z = 0;
  double gamma = 0, beta = 0, alpha = 0;  // rad
  double delta = 0;                       // m
  int at = -1;                            // provenance: 0 at Π_1, 1 at Π_2, -1 between them
};

struct AarnoEgaParams {
  // ε of [A] §6 EGA4 ("a step size parameter that will depend on the
  // gripper"): half a finger width, so the finger goes in below the edge.
  double epsilon = 0.010;
  // Δ of [A] §6 EGA5, δ = |Λ2 - Λ1| + Δ: 5 mm clearance per finger, as the
  // thesis's EGA1 limit.
  double delta_margin = 0.010;
  double max_opening = kMaxOpening;  // δ of the pinch grasps EGA1/3 and the EGA5 limit
  double min_opening = 0.0;          // δ of the opening grasps EGA2/4
  // [A] gives 8 per pair without limits. When set, an EGA5 wider than
  // max_opening is dropped (the gripper cannot open that far); counts
  // (count_aarno_hypotheses) always use 8 per pair as [A] Table 2 does.
  bool drop_infeasible = true;
  double tcp_depth_offset = 0.0;  // m along Z_TCP, see the file comment
};

// [A] §6 for one co-planar pair: EGA1(i=1), EGA1(i=2), EGA2, EGA3(1,2),
// EGA3(2,1), EGA4(1,2), EGA4(2,1), EGA5: 8 (7 if EGA5 is dropped; fewer if
// the plane is undefined, see common_plane). The plane normal ∇(p) is the
// thesis's common plane (eq. 5.2) with the camera-ray sign, because [A] does
// not say which of ±∇(p) it approaches along; EGA1/2/5 approach along -∇(p)
// (from the visible side), EGA3/4 along d. Types: EGA2, EGA4 opening ([A]
// §5: EGA4 "after positioning and opening"), others closing; pinch: EGA1,
// EGA3 ([A] §5 R_ft).
std::vector<AarnoEga> aarno_egas(const vision::Primitive3D& p1, const vision::Primitive3D& p2,
                                 const Eigen::Vector3d& camera_centre, const AarnoEgaParams& p = {});

// The rotation of the 7 parameters and back (R = Rz(α) Ry(β) Rx(γ)).
Eigen::Matrix3d aarno_rotation(const AarnoEga& e);
AarnoEga aarno_parameters(int type, const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation, double delta);

// The GraspHypothesis of an AarnoEga: TCP at the gripper centre moved by
// tcp_depth_offset along Z; type and pinch as above; side contact expected
// for EGA4 ([A] §5 R_fc); label "EGA<type>".
GraspHypothesis to_hypothesis(const AarnoEga& e, double tcp_depth_offset = 0.0);

// --- Grouping: [A] §8 --------------------------------------------------------

struct RelationThresholds {
  // [A] gives no values; the same as the thesis pipeline's contour similarity.
  double min_coplanarity = 0.85;
  double min_cocolority = 0.85;
};

struct GroupingParams {
  // Small group of Π_i: Π_i and its 3D-linked neighbours (scene.links_3d)
  // whose left-image 2D primitives are collinear, col >= this ([A] §8:
  // "collinear neighbors"; links without 2D primitives are kept).
  double neighbour_min_collinearity = 0.9;
  // Large groups with fewer primitives are discarded ([A]: "sufficiently
  // large", no number given).
  int min_large_group_size = 10;
  // Pairs of small groups from the same large group count (a cup's rim is one
  // large group and EGA2/5 need two points of it).
  bool pairs_within_large_group = true;
};

struct Grouping {
  std::vector<std::vector<int>> small_groups;  // per primitive: itself first, then its collinear neighbours (sorted)
  std::vector<int> large_group;                // per primitive: index into large_groups, -1 if discarded
  std::vector<std::vector<int>> large_groups;  // kept large groups, members sorted, groups by smallest member
};

// Small groups, large groups (transitive union of small groups), discarding
// large groups below min_large_group_size. Primitives with keep[i] == false
// (e.g. outside the region of interest) belong to no group; empty keep: all.
Grouping group_primitives(const vision::SceneRepresentation& scene, const GroupingParams& p = {},
                          const std::vector<bool>& keep = {});

// Which relations a pair must fulfil ([A] Tables 1-2: pl = co-planarity,
// col/cl = co-colority; [A]'s "col" in the table headings is co-colority, see
// the legend of Table 1; collinearity enters only through grouping).
struct RelationCombination {
  bool coplanarity = false;
  bool cocolority = false;
  friend bool operator==(const RelationCombination&, const RelationCombination&) = default;
};
// The combinations by [A] Table 1's names, as a scenario writes them.
inline constexpr std::array<Choice<RelationCombination>, 4> kRelationCombinationNames{{{"none", {false, false}},
                                                                                       {"pl", {true, false}},
                                                                                       {"col", {false, true}},
                                                                                       {"pl+col", {true, true}}}};

// [A] Table 2: hypothesis counts, 8 per qualifying pair, without grouping
// (all unordered primitive pairs, filtered by the relations) and with it (one
// pair per qualifying pair of large groups, a pair of large groups qualifying
// when some Π_i, Π_j in them relate at small-group level: every primitive of
// g_i relates to every primitive of g_j). Counting never builds hypotheses.
struct AarnoCounts {
  std::int64_t primitives = 0;           // primitives considered (inside the region of interest)
  std::int64_t large_groups = 0;
  // Without grouping: "(no gr)", "+pl", "+col", "+pl+co".
  std::int64_t no_grouping = 0, no_grouping_pl = 0, no_grouping_col = 0, no_grouping_pl_col = 0;
  // With grouping: "gr", "gr+pl", "gr+col", "gr+pl+col".
  std::int64_t grouping = 0, grouping_pl = 0, grouping_col = 0, grouping_pl_col = 0;
  std::int64_t count(bool grouped, RelationCombination r) const;
};

struct AarnoPipelineParams {
  AarnoEgaParams ega;
  RelationThresholds relations;
  GroupingParams grouping;
  RelationCombination combination{true, true};  // the relations generation requires (default gr+pl+col)
  bool use_grouping = true;
  bool use_region_of_interest = true;  // [A] has none; we drop background/robot primitives as the thesis does
  RegionOfInterest roi;
};

AarnoCounts count_aarno_hypotheses(const vision::SceneRepresentation& scene, const AarnoPipelineParams& p = {});

// [A]'s hypotheses for a scene. With grouping: per qualifying pair of large
// groups the relating primitive pair of highest cop (ties: lowest indices;
// pairs whose plane is undefined or closer than 5 mm are skipped), its 8
// EGAs. Without grouping every qualifying primitive pair gives its 8 EGAs:
// throws std::length_error above max_hypotheses (use the counts instead).
std::vector<EgaHypothesis> aarno_hypotheses(const vision::SceneRepresentation& scene,
                                            const Eigen::Vector3d& camera_centre, const AarnoPipelineParams& p = {},
                                            std::size_t max_hypotheses = 2'000'000);

// --- The thesis pipeline: thesis §5.2 ----------------------------------------

struct PopovicPipelineParams {
  PopovicEgaParams ega;
  vision::ContourSimilarityParams similarity;
  RegionOfInterest roi;
};

// What thesis Table 7.3 reports, and the hypotheses.
struct PopovicPipelineResult {
  std::vector<EgaHypothesis> hypotheses;
  int contours = 0;
  int similar_contour_pairs = 0;
  int parent_pairs = 0;           // similar pairs whose parents both lie in the region of interest
  int discarded_parent_pairs = 0; // the others
};

// Similar contour pairs -> parent primitives (middle ones) -> region of
// interest -> popovic_egas, with provenance filled in (primitive_i/j are the
// parents of contour_a/contour_b).
PopovicPipelineResult popovic_hypotheses(const vision::SceneRepresentation& scene,
                                         const Eigen::Vector3d& camera_centre, const PopovicPipelineParams& p = {});

// --- Either definition -------------------------------------------------------

struct EgaParams {
  EgaDefinition definition = EgaDefinition::popovic2008;
  PopovicPipelineParams popovic;
  AarnoPipelineParams aarno;
};

struct EgaGeneration {
  std::vector<EgaHypothesis> hypotheses;
  std::int64_t hypotheses_no_grouping = 0;  // aarno2007: the count without grouping for the same relations; popovic2008: hypotheses.size()
  PopovicPipelineResult popovic_stats;      // popovic2008 only (hypotheses moved out)
  AarnoCounts aarno_counts;                 // aarno2007 only
};

// The reflex's hypotheses in the chosen definition; camera_centre is the left
// camera's optical centre in the robot base frame.
EgaGeneration generate_egas(const vision::SceneRepresentation& scene, const Eigen::Vector3d& camera_centre,
                            const EgaParams& p = {});

}  // namespace oac::grasp
