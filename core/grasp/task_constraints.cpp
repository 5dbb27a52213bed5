#include "core/grasp/task_constraints.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/common/error.h"
#include "core/grasp/internal/task_geometry.h"

namespace semgrasp {

namespace internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The prism is cut this far above the triangle for the 3-D test: any top above the triangle
// gives the same answer.
constexpr double kPrismHeadroom = 1.0;

// How far the triangle (relative to the box centre) would have to move along +-axis to clear the
// box of half sizes h; negative when the projections are apart (the axis separates them).
double overlapAlong(const Triangle& v, const Eigen::Vector3d& h, const Eigen::Vector3d& axis) {
  const double length = axis.norm();
  if (length < 1e-12) return kInf;  // an edge parallel to a box axis: no direction to test
  const Eigen::Vector3d a = axis / length;
  const double p0 = v[0].dot(a), p1 = v[1].dot(a), p2 = v[2].dot(a);
  const double r = h.dot(a.cwiseAbs());  // the box's half extent along a
  return std::min(std::max({p0, p1, p2}) + r, r - std::min({p0, p1, p2}));
}

// The least overlap over the 13 separating-axis candidates: negative when one separates.
double leastOverlap(const Triangle& tri, const Eigen::AlignedBox3d& box) {
  const Eigen::Vector3d c = box.center(), h = box.sizes() / 2.0;
  const Triangle v{tri[0] - c, tri[1] - c, tri[2] - c};
  const Triangle edges{v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  double least = overlapAlong(v, h, edges[0].cross(edges[1]));  // the triangle's plane
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(i);
    least = std::min(least, overlapAlong(v, h, axis));  // the box's faces
    for (const Eigen::Vector3d& e : edges) least = std::min(least, overlapAlong(v, h, e.cross(axis)));
  }
  return least;
}

}  // namespace

bool triangleOverlapsBox(const Triangle& tri, const Eigen::AlignedBox3d& box) { return leastOverlap(tri, box) >= 0.0; }

double trianglePrismDepth(const Triangle& tri, const Eigen::AlignedBox3d& footprint, bool* overlaps) {
  Eigen::AlignedBox3d box = footprint;
  const double bottom = footprint.min().z();
  box.max().z() = std::max({tri[0].z(), tri[1].z(), tri[2].z(), bottom}) + kPrismHeadroom;
  *overlaps = triangleOverlapsBox(tri, box);
  if (!*overlaps) return 0.0;
  // The way out is sideways: the prism has no top, and below its bottom is the object. So the
  // depth is the 2-D penetration, seen from above, of the triangle's part above the bottom into
  // the footprint: the least overlap over the separating axes of that 2-D problem.
  std::vector<Eigen::Vector2d> part;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& a = tri[static_cast<size_t>(i)];
    const Eigen::Vector3d& b = tri[static_cast<size_t>((i + 1) % 3)];
    if (a.z() >= bottom) part.push_back(a.head<2>());
    if ((a.z() >= bottom) != (b.z() >= bottom)) part.push_back((a + (b - a) * ((bottom - a.z()) / (b.z() - a.z()))).head<2>());
  }
  const Eigen::Vector2d c = footprint.center().head<2>(), h = footprint.sizes().head<2>() / 2.0;
  double least = kInf;
  auto along = [&](const Eigen::Vector2d& axis) {
    const double length = axis.norm();
    if (length < 1e-12) return;  // a degenerate edge: no direction
    const Eigen::Vector2d a = axis / length;
    double lo = kInf, hi = -kInf;
    for (const Eigen::Vector2d& p : part) {
      lo = std::min(lo, (p - c).dot(a));
      hi = std::max(hi, (p - c).dot(a));
    }
    const double r = h.dot(a.cwiseAbs());
    least = std::min(least, std::min(hi + r, r - lo));
  };
  along(Eigen::Vector2d::UnitX());
  along(Eigen::Vector2d::UnitY());
  for (size_t i = 0; i < part.size(); ++i) {
    const Eigen::Vector2d e = part[(i + 1) % part.size()] - part[i];
    along(Eigen::Vector2d(-e.y(), e.x()));
  }
  return part.empty() ? 0.0 : std::max(0.0, least);
}

double triangleRoundColumnDepth(const Triangle& tri, const Eigen::AlignedBox3d& footprint, bool* overlaps) {
  *overlaps = false;
  const double bottom = footprint.min().z();
  const Eigen::Vector2d c = footprint.center().head<2>(), h = footprint.sizes().head<2>() / 2.0;
  if (!(h.x() > 0.0 && h.y() > 0.0)) return 0.0;
  // The triangle's part above the bottom, seen from above, with the ellipse made the unit circle.
  std::vector<Eigen::Vector2d> part;
  auto unit = [&](const Eigen::Vector3d& p) { return Eigen::Vector2d((p.x() - c.x()) / h.x(), (p.y() - c.y()) / h.y()); };
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& a = tri[static_cast<size_t>(i)];
    const Eigen::Vector3d& b = tri[static_cast<size_t>((i + 1) % 3)];
    if (a.z() >= bottom) part.push_back(unit(a));
    if ((a.z() >= bottom) != (b.z() >= bottom)) part.push_back(unit(a + (b - a) * ((bottom - a.z()) / (b.z() - a.z()))));
  }
  if (part.empty()) return 0.0;
  // The least distance from the centre to the part: 0 when the centre is inside it, else to its
  // nearest edge (a part seen edge-on is a segment: its edges are still its outline).
  double least = kInf;
  for (size_t i = 0; i < part.size(); ++i) {
    const Eigen::Vector2d& a = part[i];
    const Eigen::Vector2d e = part[(i + 1) % part.size()] - a;
    const double len2 = e.squaredNorm();
    const double t = len2 > 1e-24 ? std::clamp(-a.dot(e) / len2, 0.0, 1.0) : 0.0;
    least = std::min(least, (a + t * e).norm());
  }
  if (part.size() >= 3) {
    bool pos = false, neg = false;
    for (size_t i = 0; i < part.size(); ++i) {
      const Eigen::Vector2d& a = part[i];
      const Eigen::Vector2d& b = part[(i + 1) % part.size()];
      const double side = a.x() * b.y() - a.y() * b.x();  // the centre's side of edge a -> b
      pos = pos || side > 1e-15;
      neg = neg || side < -1e-15;
    }
    if (pos != neg) least = 0.0;  // on one side of every edge: inside
  }
  *overlaps = least <= 1.0;
  return *overlaps ? (1.0 - least) * std::min(h.x(), h.y()) : 0.0;
}

}  // namespace internal

namespace {

constexpr double kSlack = 0.005;  // contacts this close to a part's box count as on it
constexpr double kShortfallPerMetre = 10.0;  // shortfall: 1 per unmet condition, plus this per metre off
// Hook: a contact is in a finger's curl when it lies beyond the bar's centre line, seen from the
// palm, by at least this fraction of the bar's half thickness (about 15 degrees past the side of
// a round bar). A fingertip pinch presses on the bar's sides, at about 0.
constexpr double kCurlFraction = 0.25;
constexpr int kHookFingers = 2;  // fingers a hook needs in its curl
constexpr double kNoLongAxis = 0.9;  // a grip whose second side is this share of its longest has no long axis
constexpr double kSectionHalfWidth = 0.005;  // the bar's section at a contact: the surface this near it along the bar
constexpr int kGripSides = 2;    // sides (the palm side, each finger) a grip must be held from

const PartRegion& needPart(const ObjectModel& o, const std::string& name, const std::string& task) {
  const PartRegion* p = o.part(name);
  if (p == nullptr) throw InvalidArgument("task " + task + " needs the part '" + name + "', which " + o.info.name + " lacks");
  return *p;
}

bool inBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p, double slack) {
  return (p.array() >= box.min().array() - slack).all() && (p.array() <= box.max().array() + slack).all();
}

// The closing DOF that moves `link` (the first met walking from the link to the root), or "" when
// none does: the palm and the knuckles (the spread links, turned by the spread DOF or fixed). A
// knuckle sits at the palm's end of its finger, on the palm's side of any curl: it counts as palm.
std::string fingerOf(const HandModel& hand, int link) {
  while (link >= 0 && static_cast<size_t>(link) < hand.links().size()) {
    const int j = hand.links()[static_cast<size_t>(link)].parentJoint;
    if (j < 0) return "";
    for (const HandDof& dof : hand.dofs())
      if (dof.closes && std::find(dof.joints.begin(), dof.joints.end(), j) != dof.joints.end()) return dof.name;
    link = hand.joints()[static_cast<size_t>(j)].parentLink;
  }
  return "";
}

// Which sides of the hand touch: the palm side (palm or knuckles) and the fingers by name.
// A contact without a valid link (hand-made) belongs to neither.
struct HandSides {
  bool palm = false;
  std::map<std::string, std::vector<const Contact*>> fingers;
  int count() const { return (palm ? 1 : 0) + static_cast<int>(fingers.size()); }
};

HandSides sidesTouching(const HandModel& hand, const std::vector<Contact>& contacts) {
  HandSides s;
  for (const Contact& c : contacts) {
    if (c.link < 0 || static_cast<size_t>(c.link) >= hand.links().size()) continue;
    const std::string f = fingerOf(hand, c.link);
    if (f.empty())
      s.palm = true;
    else
      s.fingers[f].push_back(&c);
  }
  return s;
}

int closingFingerCount(const HandModel& hand) {
  return static_cast<int>(std::count_if(hand.dofs().begin(), hand.dofs().end(), [](const HandDof& d) { return d.closes; }));
}

ConstraintCheck contactsOn(const PartRegion& part, const std::vector<Contact>& contacts) {
  ConstraintCheck r;
  if (contacts.empty()) {
    r.detail = "no contacts";
    return r;
  }
  int off = 0;
  double worst = 0.0;  // metres beyond the box (and its slack) of the farthest contact off it
  for (const Contact& c : contacts) {
    if (inBox(part.box, c.position, kSlack)) continue;
    ++off;
    worst = std::max(worst, part.box.exteriorDistance(c.position) - kSlack);
  }
  r.ok = off == 0;
  r.shortfall = r.ok ? 0.0 : static_cast<double>(off) / static_cast<double>(contacts.size()) + kShortfallPerMetre * worst;
  std::ostringstream os;
  os << (contacts.size() - static_cast<size_t>(off)) << " of " << contacts.size() << " contacts on the " << part.name;
  if (!r.ok) os << " (FAILS: every contact on the " << part.name << ")";
  r.detail = os.str();
  return r;
}

// answer-call, hold-and-drill: every contact on the grip, and the grip held from two sides.
ConstraintCheck gripHeld(const PartRegion& grip, const HandModel& hand, const std::vector<Contact>& contacts) {
  ConstraintCheck r = contactsOn(grip, contacts);
  if (contacts.empty()) return r;
  const HandSides sides = sidesTouching(hand, contacts);
  const bool twoSided = sides.count() >= kGripSides;
  r.ok = r.ok && twoSided;
  r.shortfall += static_cast<double>(kGripSides - std::min(kGripSides, sides.count())) / kGripSides;
  r.detail += ", held from " + std::to_string(sides.count()) + " side" + (sides.count() == 1 ? "" : "s") + " (palm side " +
              (sides.palm ? "touches" : "free") + ", " + std::to_string(sides.fingers.size()) + " fingers)" +
              (twoSided ? "" : ": FAILS: a grip is held from at least 2 sides (palm side or distinct fingers)");
  return r;
}

// pour-water: no link surface in the opening's column: the ellipse inscribed in its box (a mug's
// mouth is round: the box's corners are outside it), from its bottom upward.
ConstraintCheck openingFree(const PartRegion& opening, const HandModel& hand, const HandState& state) {
  Eigen::AlignedBox3d prism = opening.box;
  prism.max().z() = std::numeric_limits<double>::infinity();
  const auto poses = hand.linkPoses(state);
  int inside = 0;
  double depth = 0.0;  // metres: the deepest link triangle's least way out of the prism
  std::string first;
  for (size_t l = 0; l < poses.size(); ++l) {
    const TriangleMesh& mesh = hand.links()[l].mesh;
    std::vector<Eigen::Vector3d> world(mesh.vertices.size());
    Eigen::AlignedBox3d bounds;
    for (size_t i = 0; i < world.size(); ++i) bounds.extend(world[i] = poses[l] * mesh.vertices[i]);
    if (mesh.empty() || !bounds.intersects(prism)) continue;
    bool over = false;
    for (const Eigen::Vector3i& t : mesh.triangles) {
      const internal::Triangle tri{world[t[0]], world[t[1]], world[t[2]]};
      Eigen::AlignedBox3d tb(tri[0]);
      if (!tb.extend(tri[1]).extend(tri[2]).intersects(prism)) continue;  // the cheap test first
      bool overlaps = false;
      const double d = internal::triangleRoundColumnDepth(tri, opening.box, &overlaps);
      over = over || overlaps;
      depth = std::max(depth, d);
    }
    if (over && inside++ == 0) first = hand.links()[l].name;
  }
  ConstraintCheck r;
  r.ok = inside == 0;
  r.shortfall = r.ok ? 0.0 : static_cast<double>(inside) / static_cast<double>(std::max<size_t>(1, poses.size())) +
                                 kShortfallPerMetre * depth;
  std::ostringstream os;
  if (r.ok) {
    os << "no hand link surface over the opening";
  } else {
    os << "FAILS: no hand over the opening: " << inside << (inside == 1 ? " link reaches" : " links reach") << " into the opening's column ("
       << first << ", " << std::fixed << std::setprecision(1) << depth * 1000.0 << " mm deep)";
  }
  r.detail = os.str();
  return r;
}

// Handle tasks, where: every contact on the grip and the grasp's centre (the mean contact) in the
// grip's middle third. All contacts inside the middle third would be unreachable: the Barrett's
// fingers 1 and 2 alone span 75 mm along a bar.
ConstraintCheck atMidThird(const PartRegion& grip, const PartRegion& mid, const std::vector<Contact>& contacts) {
  ConstraintCheck where = contactsOn(grip, contacts);
  if (contacts.empty()) return where;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Contact& c : contacts) centre += c.position;
  centre /= static_cast<double>(contacts.size());
  const bool centred = inBox(mid.box, centre, kSlack);
  where.ok = where.ok && centred;
  where.shortfall += centred ? 0.0 : 1.0;
  std::ostringstream os;
  os << ", centre (" << std::fixed << std::setprecision(3) << centre.x() << ", " << centre.y() << ", " << centre.z() << ") "
     << (centred ? "in" : "outside") << " the " << mid.name << (centred ? "" : " (FAILS: the grasp centred on the grip's middle third)");
  where.detail += os.str();
  return where;
}

// A convex polygon: a triangle clipped by the six faces of a box has at most 9 corners; the
// room beyond is for rounding near a face, and add() never writes past it.
struct Polygon {
  std::array<Eigen::Vector3d, 16> p;
  int n = 0;
  void add(const Eigen::Vector3d& v) {
    if (static_cast<size_t>(n) < p.size()) p[static_cast<size_t>(n++)] = v;
  }
};

// Sutherland-Hodgman: the part of a triangle inside an axis-aligned box.
Polygon clipToBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::AlignedBox3d& box) {
  Polygon poly;
  poly.p[0] = a;
  poly.p[1] = b;
  poly.p[2] = c;
  poly.n = 3;
  for (int axis = 0; axis < 3; ++axis)
    for (const double sign : {1.0, -1.0}) {  // inside: sign * (p[axis] - bound) >= 0
      const double bound = sign > 0 ? box.min()[axis] : box.max()[axis];
      Polygon out;
      for (int i = 0; i < poly.n; ++i) {
        const Eigen::Vector3d& u = poly.p[static_cast<size_t>(i)];
        const Eigen::Vector3d& v = poly.p[static_cast<size_t>((i + 1) % poly.n)];
        const double du = sign * (u[axis] - bound), dv = sign * (v[axis] - bound);
        if (du >= 0.0) out.add(u);
        if ((du >= 0.0) != (dv >= 0.0)) out.add(u + (v - u) * (du / (du - dv)));
      }
      for (int i = 0; i < out.n; ++i) poly.p[static_cast<size_t>(i)] = out.p[static_cast<size_t>(i)];  // only the corners set
      poly.n = out.n;
    }
  return poly;
}

// The bar's cross-section, in the plane perpendicular to the grip's long axis.
struct BarSection {
  int axes[2] = {1, 2};  // the two box axes spanning the section
  Eigen::AlignedBox2d bounds;
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {p[axes[0]], p[axes[1]]}; }
};

// The object's triangles in the grip box (and its slack), from which the bar's section at a
// contact is read: a lever's part box also holds its bend, so the box's centre line need not be
// the bar's where the fingers are.
struct GripSurface {
  int along = 0;  // the grip's long axis: its box's longest side
  Eigen::AlignedBox3d box;
  std::vector<Eigen::Matrix3d> triangles;  // corners as columns
  BarSection fallback;                     // the box's own section
};

GripSurface gripSurface(const ObjectModel& object, const PartRegion& grip, const Eigen::Vector3d& palm) {
  GripSurface g;
  const Eigen::Vector3d size = grip.box.sizes();
  size.maxCoeff(&g.along);
  // A grip with no long axis (a knob: its two longest sides within kNoLongAxis) has no bar
  // direction of its own. The bar is then read across the palm's offset from the grip, on the
  // side along which the palm is nearest its centre, so that the check turns with the grasp and
  // not with the frame's axes (a knob's hook passed at yaw 0 and failed at yaw 90).
  int next = -1;
  for (int a = 0; a < 3; ++a)
    if (a != g.along && (next < 0 || size[a] > size[next])) next = a;
  if (size[next] >= kNoLongAxis * size[g.along]) {
    const Eigen::Vector3d offset = (palm - grip.box.center()).cwiseAbs();
    if (offset[next] < offset[g.along]) g.along = next;
  }
  g.box = Eigen::AlignedBox3d(grip.box.min().array() - kSlack, grip.box.max().array() + kSlack);
  const TriangleMesh& m = object.mesh;
  for (const Eigen::Vector3i& t : m.triangles) {
    Eigen::Matrix3d tri;
    tri << m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]];
    if (Eigen::AlignedBox3d(tri.rowwise().minCoeff(), tri.rowwise().maxCoeff()).intersects(g.box)) g.triangles.push_back(tri);
  }
  g.fallback.axes[0] = (g.along + 1) % 3;
  g.fallback.axes[1] = (g.along + 2) % 3;
  g.fallback.bounds = Eigen::AlignedBox2d(g.fallback.project(grip.box.min()), g.fallback.project(grip.box.max()));
  return g;
}

// The bar where a contact is: the bounds of the grip's surface within kSectionHalfWidth of the
// contact along the long axis; the grip box's section where the mesh has no surface there.
BarSection sectionAt(const GripSurface& g, const Eigen::Vector3d& contact) {
  BarSection s = g.fallback;
  s.bounds.setEmpty();
  Eigen::AlignedBox3d slab = g.box;
  slab.min()[g.along] = contact[g.along] - kSectionHalfWidth;
  slab.max()[g.along] = contact[g.along] + kSectionHalfWidth;
  for (const Eigen::Matrix3d& t : g.triangles) {
    if (t.row(g.along).maxCoeff() < slab.min()[g.along] || t.row(g.along).minCoeff() > slab.max()[g.along]) continue;
    const Polygon piece = clipToBox(t.col(0), t.col(1), t.col(2), slab);
    for (int i = 0; i < piece.n; ++i) s.bounds.extend(s.project(piece.p[static_cast<size_t>(i)]));
  }
  if (s.bounds.isEmpty()) s.bounds = g.fallback.bounds;
  return s;
}

// Metres a contact lies beyond the bar's centre line, seen from the palm, less the curl's need:
// >= 0 when it is in a finger's curl; -inf when the palm is on the centre line (no near side).
double curlMargin(const GripSurface& g, const Eigen::Vector3d& palm, const Eigen::Vector3d& contact, double* halfThickness) {
  const BarSection s = sectionAt(g, contact);
  const Eigen::Vector2d centre = s.bounds.center(), half = s.bounds.sizes() / 2.0;
  const Eigen::Vector2d d = s.project(palm) - centre;
  *halfThickness = half.maxCoeff();
  if (d.norm() < 1e-6) return -std::numeric_limits<double>::infinity();
  const Eigen::Vector2d towardPalm = d.normalized();
  *halfThickness = std::abs(towardPalm.x()) * half.x() + std::abs(towardPalm.y()) * half.y();  // along towardPalm
  const double beyond = -(s.project(contact) - centre).dot(towardPalm);
  return beyond - kCurlFraction * *halfThickness;
}

// push-sideways: at least two fingers hold the bar in their curl, the palm side free.
ConstraintCheck hook(const ConstraintCheck& where, const ObjectModel& object, const PartRegion& grip, const HandModel& hand,
                     const HandState& state, const std::vector<Contact>& contacts) {
  const HandSides sides = sidesTouching(hand, contacts);
  const Eigen::Vector3d palm = (state.wrist * hand.palmFrame()).translation();
  const GripSurface surface = gripSurface(object, grip, palm);
  // Each closing finger's cost toward the hook: 0 when curled around the bar, 0.25..0.5 when it
  // touches short of that (by how far, in bar thicknesses), 0.5 when it does not touch.
  std::vector<double> costs;
  int curled = 0;
  for (const HandDof& dof : hand.dofs()) {
    if (!dof.closes) continue;
    const auto it = sides.fingers.find(dof.name);
    double best = -std::numeric_limits<double>::infinity(), bestHalf = 0.0;
    if (it != sides.fingers.end())
      for (const Contact* c : it->second) {
        double half = 0.0;
        const double m = curlMargin(surface, palm, c->position, &half);
        if (m > best) {
          best = m;
          bestHalf = half;
        }
      }
    if (best >= 0.0) ++curled;
    // A contact on the bar's near face is (1 + kCurlFraction) half thicknesses short.
    const double shortBy = std::isfinite(best) ? -best / std::max((1.0 + kCurlFraction) * bestHalf, 1e-6) : 1.0;
    costs.push_back(best >= 0.0 ? 0.0 : 0.25 + 0.25 * std::min(1.0, shortBy));
  }
  std::sort(costs.begin(), costs.end());
  const bool curl = curled >= kHookFingers;
  ConstraintCheck r;
  r.ok = where.ok && !sides.palm && curl;
  r.shortfall = where.shortfall + (sides.palm ? 1.0 : 0.0);
  for (size_t i = 0; i < costs.size() && i < static_cast<size_t>(kHookFingers); ++i) r.shortfall += costs[i];
  std::ostringstream os;
  os << where.detail << (sides.palm ? ", palm side (palm or knuckle) touches: FAILS: a hook keeps the palm free" : ", palm free") << ", "
     << sides.fingers.size() << " fingers touch, " << curled << " curl behind the bar";
  if (!curl) os << ": FAILS: a hook needs " << kHookFingers << " fingers with a contact beyond the bar's centre line from the palm";
  r.detail = os.str();
  return r;
}

// pull-push: the palm side and every finger touch.
ConstraintCheck power(const ConstraintCheck& where, const HandModel& hand, const std::vector<Contact>& contacts) {
  const HandSides sides = sidesTouching(hand, contacts);
  const int all = closingFingerCount(hand);
  const int touching = static_cast<int>(sides.fingers.size());
  ConstraintCheck r;
  r.ok = where.ok && sides.palm && touching == all;
  r.shortfall = where.shortfall + (sides.palm ? 0.0 : 1.0) + static_cast<double>(all - std::min(all, touching)) / std::max(1, all);
  std::ostringstream os;
  os << where.detail << (sides.palm ? ", palm side touches" : ", palm side does not touch") << ", " << touching << " of " << all
     << " fingers touch";
  if (!(sides.palm && touching == all)) os << ": FAILS: a power grasp needs the palm (or a knuckle) and every finger";
  r.detail = os.str();
  return r;
}

}  // namespace

std::vector<std::string> partsOfTask(const std::string& task) {
  const TaskEntry* e = findTask(task);
  return e ? e->parts : std::vector<std::string>{};
}

bool taskCheckable(const std::string& task, const ObjectModel& object) {
  const auto parts = partsOfTask(task);
  return !parts.empty() && std::all_of(parts.begin(), parts.end(), [&](const std::string& n) { return object.part(n) != nullptr; });
}

std::string taskTargetPart(const std::string& task) {
  const TaskEntry* e = findTask(task);
  return e ? e->aimPart : "";
}

ConstraintCheck checkTaskConstraint(const std::string& task, const ObjectModel& object, const HandModel& hand,
                                    const HandState& state, const std::vector<Contact>& contacts) {
  const auto tasks = tasksOfClass(object.info.objectClass);
  if (std::find(tasks.begin(), tasks.end(), task) == tasks.end()) {
    std::string known;
    for (const auto& t : tasks) known += (known.empty() ? "" : ", ") + t;
    throw InvalidArgument("unknown task '" + task + "' for class '" + object.info.objectClass + "' (it has: " +
                          (known.empty() ? "none" : known) + ")");
  }
  const TaskEntry& e = *findTask(task);  // a task of a class is in the table
  const PartRegion& part = needPart(object, e.parts.front(), task);
  switch (e.rule) {
    case TaskRule::KeepClear:
      return openingFree(part, hand, state);
    case TaskRule::HeldByPart:
      return gripHeld(part, hand, contacts);
    case TaskRule::PowerAtMiddle:
      return power(atMidThird(part, needPart(object, e.parts.at(1), task), contacts), hand, contacts);
    case TaskRule::HookAtMiddle:
      return hook(atMidThird(part, needPart(object, e.parts.at(1), task), contacts), object, part, hand, state, contacts);
  }
  throw std::logic_error("task '" + task + "': a rule without a check");
}

ConstraintCheck checkTaskConstraintIn(const std::string& task, const ObjectModel& object, const HandModel& hand,
                                      const Eigen::Isometry3d& objectFromWorld, const HandState& state,
                                      const std::vector<Contact>& contacts) {
  HandState own = state;
  own.wrist = objectFromWorld * state.wrist;
  std::vector<Contact> ownContacts = contacts;
  for (Contact& c : ownContacts) {
    c.position = objectFromWorld * c.position;
    c.normal = objectFromWorld.linear() * c.normal;
    c.handPoint = objectFromWorld * c.handPoint;
  }
  return checkTaskConstraint(task, object, hand, own, ownContacts);
}

}  // namespace semgrasp
