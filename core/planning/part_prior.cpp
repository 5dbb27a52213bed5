#include "core/planning/part_prior.h"

#include <cmath>
#include <functional>
#include <optional>

#include "core/geometry/solid_centroid.h"
#include "core/planning/hollow_opening.h"
#include "core/planning/part_registration.h"
#include "core/mesh/mirror_symmetry.h"
#include "core/mesh/surface_extent.h"
#include "core/mesh/waist_band.h"

namespace semgrasp {

namespace {

constexpr double kInsideSlack = 5e-4;  // metres: a part drawn flush with its parent is inside it
constexpr double kBandGap = 1e-3;      // metres: the band under a part starts this far below it
constexpr double kBandDepth = 0.3;     // ... and is this share of the part's height deep
constexpr double kSupportShare = 0.5;  // a support is narrower than this share of the part's length
constexpr double kSectionShare = 0.4;  // a lying part's section is measured in this middle share of its length
constexpr double kWaistMatch = 0.15;   // a part is the waist when each end is within this share of the waist's length of it

// A part's side counts as the surface's end within this: labels are drawn by hand and rounded.
double endTolerance(double size) { return std::max(2e-3, 0.03 * size); }

int longestSide(const Eigen::AlignedBox3d& box) {
  Eigen::Index a = 0;
  box.sizes().maxCoeff(&a);
  return static_cast<int>(a);
}

bool inside(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return (a.min().array() >= b.min().array() - kInsideSlack).all() && (a.max().array() <= b.max().array() + kInsideSlack).all();
}

// The support beneath a lying part: the surface in a band under the part's bottom (its
// footprint across `axis`), when it is narrow beside the part, as a lever's neck is beside its
// arm. None for an upright part or where the band holds more than a support.
std::optional<Extent> supportUnder(const TriangleMesh& mesh, const Eigen::Isometry3d& frame, const Eigen::AlignedBox3d& part,
                                   int axis) {
  if (axis == 2) return std::nullopt;
  Eigen::AlignedBox3d band = part;
  band.max().z() = part.min().z() - kBandGap;
  band.min().z() = part.min().z() - kBandDepth * part.sizes().z();
  if (band.isEmpty()) return std::nullopt;
  const auto e = surfaceExtent(mesh, frame, band, axis);
  if (!e || e->max - e->min > kSupportShare * part.sizes()[axis]) return std::nullopt;
  return e;
}

// The slab in which a lying part's section is measured: the middle of its length, its own height
// band, and across it (horizontally) the whole object, so a thicker target part is found whole.
Eigen::AlignedBox3d sectionSlab(const Eigen::AlignedBox3d& part, int axis, const Eigen::AlignedBox3d& bounds) {
  Eigen::AlignedBox3d slab = part;
  const double half = 0.5 * kSectionShare * part.sizes()[axis], mid = part.center()[axis];
  slab.min()[axis] = mid - half;
  slab.max()[axis] = mid + half;
  const int across = 1 - axis;
  slab.min()[across] = bounds.min()[across];
  slab.max()[across] = bounds.max()[across];
  return slab;
}

// The section rule's test on the source: the part's box is as wide as its solid in the middle of
// its length (a grip drawn tight across the arm it labels).
bool sectionIsSolid(const TriangleMesh& mesh, const Eigen::AlignedBox3d& part, int axis) {
  if (axis == 2) return false;
  const auto s = surfaceBox(mesh, Eigen::Isometry3d::Identity(), sectionSlab(part, axis, mesh.bounds()));
  if (!s) return false;
  const int a = 1 - axis;
  const double tol = endTolerance(part.sizes()[a]);
  return std::abs(s->min()[a] - part.min()[a]) <= tol && std::abs(s->max()[a] - part.max()[a]) <= tol;
}

// The waist rule's test on the source: a part whose ends are those of the waist found in its
// range. An upright part's width is measured across its wider horizontal side; a lying part's
// section along its length by its area.
std::optional<SectionCut> waistOf(const TriangleMesh& mesh, const Eigen::AlignedBox3d& part, const PartFit& f) {
  if (f.parent >= 0 || f.hollow) return std::nullopt;
  const SectionCut cut = f.axis == 2 ? SectionCut{2, part.sizes().x() >= part.sizes().y() ? 0 : 1} : SectionCut{f.axis, kSectionArea};
  const int a = cut.along;
  const auto w = waistBand(mesh, Eigen::Isometry3d::Identity(), cut, part.min()[a], part.max()[a]);
  if (!w) return std::nullopt;
  const double tol = kWaistMatch * (w->max - w->min);
  if (std::abs(part.min()[a] - w->min) <= tol && std::abs(part.max()[a] - w->max) <= tol) return cut;
  return std::nullopt;
}

// The waist rule on one placed box: each end beyond the target's waist (found near the box's
// range) is moved to it.
void keepInWaist(const SectionCut& cut, const TriangleMesh& target, const Eigen::Isometry3d& frame, Eigen::AlignedBox3d& box) {
  const int a = cut.along;
  const auto w = waistBand(target, frame, cut, box.min()[a], box.max()[a]);
  if (!w) return;
  const double lo = std::max(w->min, box.min()[a]), hi = std::min(w->max, box.max()[a]);
  if (!(lo < hi)) return;
  box.min()[a] = lo;
  box.max()[a] = hi;
}

PartFit fitOf(const std::vector<PartRegion>& parts, size_t i, const TriangleMesh& mesh) {
  PartFit f;
  const Eigen::AlignedBox3d& box = parts[i].box;
  for (size_t j = 0; j < parts.size(); ++j) {  // the smallest part strictly holding this one
    if (j == i || !inside(box, parts[j].box) || inside(parts[j].box, box)) continue;
    if (f.parent < 0 || parts[j].box.volume() < parts[static_cast<size_t>(f.parent)].box.volume()) f.parent = static_cast<int>(j);
  }
  f.axis = longestSide(box);
  const Eigen::Index a = f.axis;
  const double tol = endTolerance(box.sizes()[a]);
  if (const auto e = surfaceExtent(mesh, Eigen::Isometry3d::Identity(), box, f.axis)) {
    f.toMin = std::abs(e->min - box.min()[a]) <= tol;
    f.toMax = std::abs(e->max - box.max()[a]) <= tol;
  }
  f.hollow = f.parent < 0 && planner::isHollowOpening(mesh, box);
  f.section = f.parent < 0 && !f.hollow && sectionIsSolid(mesh, box, f.axis);
  f.waist = waistOf(mesh, box, f);
  if (const auto s = supportUnder(mesh, Eigen::Isometry3d::Identity(), box, f.axis)) {
    f.fromSupport = !f.toMin && std::abs(box.min()[a] - s->max) <= tol   ? -1
                    : !f.toMax && std::abs(box.max()[a] - s->min) <= tol ? 1
                                                                         : 0;
  }
  return f;
}

Eigen::AlignedBox3d mapBox(const Eigen::AlignedBox3d& box, const Eigen::AlignedBox3d& from, const Eigen::AlignedBox3d& to) {
  Eigen::AlignedBox3d m;
  m.extend(mapByProportions(box.min(), from, to));
  m.extend(mapByProportions(box.max(), from, to));
  return m;
}

// The ends rule on one placed box (see the header): each end the source's surface or support
// gave is measured on the target's; on a centred axis (a symmetric target) a measured end
// measures both. True when both ends were measured.
bool carryEnds(const PartFit& f, bool bothEnds, const TriangleMesh& target, const Eigen::Isometry3d& frame,
               Eigen::AlignedBox3d& box) {
  const int a = f.axis;
  double lo = box.min()[a], hi = box.max()[a];
  bool loMeasured = false, hiMeasured = false;
  if (f.toMin || f.toMax) {
    if (const auto e = surfaceExtent(target, frame, box, a)) {
      if (f.toMin || bothEnds) {
        lo = e->min;
        loMeasured = true;
      }
      if (f.toMax || bothEnds) {
        hi = e->max;
        hiMeasured = true;
      }
    }
  }
  if (f.fromSupport != 0 && !bothEnds) {
    if (const auto s = supportUnder(target, frame, box, a)) {
      if (f.fromSupport < 0) {
        lo = s->max;
        loMeasured = true;
      } else {
        hi = s->min;
        hiMeasured = true;
      }
    }
  }
  if (!(lo < hi)) return false;
  box.min()[a] = lo;
  box.max()[a] = hi;
  return loMeasured && hiMeasured;
}

// The section rule on one placed box: across it takes the target's solid in the middle of its
// length, found within the height band proportions gave it; with `height`, that band too.
void measureSection(int axis, bool height, const TriangleMesh& target, const Eigen::Isometry3d& frame,
                    const Eigen::AlignedBox3d& bounds, Eigen::AlignedBox3d& box) {
  const auto s = surfaceBox(target, frame, sectionSlab(box, axis, bounds));
  if (!s) return;
  for (int a : {1 - axis, 2}) {
    if (a == 2 && !height) continue;
    box.min()[a] = s->min()[a];
    box.max()[a] = s->max()[a];
  }
}

}  // namespace

PartPrior sourcePartPrior(const ObjectModel& source) {
  PartPrior p;
  p.parts = source.info.parts;
  p.bounds = source.mesh.bounds();
  for (int a = 0; a < 2; ++a) p.symmetric[a] = mirrorAgreement(source.mesh, Eigen::Isometry3d::Identity(), a) >= kMirrorSymmetric;
  for (size_t i = 0; i < p.parts.size(); ++i) p.fits.push_back(fitOf(p.parts, i, source.mesh));
  return p;
}

PartPrior registeredPartPrior(const ObjectModel& source) {
  PartPrior p = sourcePartPrior(source);
  p.registered = true;
  p.surface = source.mesh;
  return p;
}

Eigen::Vector3d mapByProportions(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& from, const Eigen::AlignedBox3d& to) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    const double size = from.sizes()[i];
    const double t = size > 1e-9 ? (p[i] - from.min()[i]) / size : 0.5;
    out[i] = to.min()[i] + t * to.sizes()[i];
  }
  return out;
}

std::optional<Eigen::Vector3d> PlacedParts::aimAt(const std::string& name) const {
  for (size_t i = 0; i < parts.size() && i < aims.size(); ++i)
    if (parts[i].name == name) return frame * aims[i];
  return std::nullopt;
}

PlacedParts placeParts(const PartPrior& prior, const TriangleMesh& posedTarget, double headingDeg) {
  PlacedParts out;
  out.frame = prior.onTarget ? prior.frame
                             : Eigen::Isometry3d(Eigen::AngleAxisd(headingDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  const Eigen::Isometry3d back = out.frame.inverse();
  Eigen::AlignedBox3d& target = out.bounds;
  for (const auto& v : posedTarget.vertices) target.extend(back * v);
  auto aimAtSolid = [&] {
    const MeshQuery query(posedTarget);
    for (const PartRegion& r : out.parts) {
      Eigen::Vector3d aim = r.box.center();
      // A lying part is aimed at its solid's height. Lying is judged by the placed box: by the
      // source part's own axis (PlacedParts::axes) the drills met both bars on 7 of 18 rows over
      // seeds 1-3, against 9 (docs/method.md).
      if (longestSide(r.box) != 2) aim.z() = solidCentroidIn(query, out.frame, r.box).value_or(aim).z();
      out.aims.push_back(aim);
    }
  };
  if (prior.onTarget) {
    out.parts = prior.parts;
    aimAtSolid();
    return out;
  }
  if (prior.registered) {
    TriangleMesh turnedBack = posedTarget;
    turnedBack.transform(back);
    const SurfaceRegistration reg = registerSurfaces(prior.surface, turnedBack);
    CarriedParts carried = carryPartsByLabels(prior.surface, prior.parts, turnedBack, reg);
    out.parts = carried.parts;
    out.measured = carried.labelled;
    // Nesting, as the rules have it: a part inside another keeps its proportions within it (a
    // grip_mid by its own labels was 12 mm off on the levers, its IoU 0.62 against 0.63 by rules).
    std::vector<bool> done(out.parts.size(), false);
    std::function<void(size_t)> nest = [&](size_t i) {
      if (done[i]) return;
      done[i] = true;
      const int parent = i < prior.fits.size() ? prior.fits[i].parent : -1;
      if (parent < 0) return;
      const auto pi = static_cast<size_t>(parent);
      nest(pi);
      out.parts[i].box = mapBox(prior.parts[i].box, prior.parts[pi].box, out.parts[pi].box);
      out.measured[i] = out.measured[pi];
    };
    for (size_t i = 0; i < out.parts.size(); ++i) nest(i);
    for (size_t i = 0; i < out.parts.size(); ++i)
      out.axes.push_back(i < prior.fits.size() ? prior.fits[i].axis : longestSide(out.parts[i].box));
    aimAtSolid();
    return out;
  }
  for (int a = 0; a < 2; ++a)
    out.centred[a] = !prior.symmetric[a] && mirrorAgreement(posedTarget, back, a) >= kMirrorSymmetric;
  const bool fitted = prior.fits.size() == prior.parts.size();
  out.parts.resize(prior.parts.size());
  out.measured.assign(prior.parts.size(), false);
  out.axes.assign(prior.parts.size(), 0);
  std::vector<bool> placed(prior.parts.size(), false);
  // Parents first (strict containment has no cycles).
  std::function<void(size_t)> place = [&](size_t i) {
    if (placed[i]) return;
    const PartFit f = fitted ? prior.fits[i] : PartFit{};
    PartRegion m{prior.parts[i].name, Eigen::AlignedBox3d()};
    if (f.parent >= 0) {
      const auto parent = static_cast<size_t>(f.parent);
      place(parent);
      m.box = mapBox(prior.parts[i].box, prior.parts[parent].box, out.parts[parent].box);
      out.measured[i] = out.measured[parent];
    } else {
      m.box = mapBox(prior.parts[i].box, prior.bounds, target);
      for (int a = 0; a < 2; ++a) {
        if (!out.centred[a]) continue;
        const double shift = target.center()[a] - m.box.center()[a];
        m.box.min()[a] += shift;
        m.box.max()[a] += shift;
      }
      const bool bothEnds = f.axis < 2 && out.centred[static_cast<size_t>(f.axis)];
      out.measured[i] = carryEnds(f, bothEnds, posedTarget, back, m.box);
      // The source's band under its section held its support's top (a lever's neck); a target
      // with a post at each end has no such support under the part, so its band is the section.
      // A lever keeps its proportions: measured, its wider grip aimed the hook's palm at the arm
      // (0 of 3200 samples predicted to fit at yaw 90, against 22).
      if (f.section && bothEnds) measureSection(f.axis, f.fromSupport != 0, posedTarget, back, target, m.box);
      if (f.waist) keepInWaist(*f.waist, posedTarget, back, m.box);
      if (f.hollow)
        if (const auto measured = planner::measureHollowOpening(posedTarget, out.frame, m.box)) {
          m.box = *measured;
          out.measured[i] = true;
        }
    }
    out.axes[i] = fitted ? f.axis : longestSide(m.box);
    out.parts[i] = m;
    placed[i] = true;
  };
  for (size_t i = 0; i < prior.parts.size(); ++i) place(i);
  aimAtSolid();
  return out;
}

}  // namespace semgrasp
