#pragma once
// Where the task's parts are on the target, as the planner may know it. The paper's target is an
// unlabelled scan, so by default the planner carries the source's part regions over: each box is
// mapped by the bounding-box proportions of source and target, the target's box measured in the
// frame of its estimated heading (objects stand upright in their class frame, so heading and
// proportions are all that is unknown). A person who labels the target may give its own parts
// instead (onTarget: plan --target-parts). The planner uses the parts to aim its search, to
// predict whether a grasp fits the task, and to rank; the independent check of a result always
// reads the target's own parts, never these.
//
// Proportions alone cannot carry a lever's parts onto a bar: the lever has one post at one end,
// the bar a post at each. These rules, each read from the source's own geometry, do:
//  - symmetry: on a target that is mirror-symmetric along x or y where the source is not, a part
//    (one of a kind) must be symmetric itself: it is centred on the mirror plane;
//  - ends: a part that runs to the end of the source's surface along its long axis (a grip to
//    the lever's tip) runs to the end of the target's surface in the same slab (on a symmetric
//    target, at both ends); a lying part that starts where the support beneath it ends (a
//    lever's grip at its neck) starts where the target's support ends;
//  - nesting: a part inside another (grip_mid inside grip) keeps its proportions within that
//    part, not within the whole object;
//  - section: a lying part drawn as wide as the source's solid in the middle of its length (a
//    grip drawn tight across a lever's arm), carried onto a symmetric target (its ends measured
//    at both ends), takes the width of the target's solid there, found in the height band
//    proportions give it. Where the source's band reached down to its support (the lever's
//    neck), a target with a post at each end has none under the part, so the band is the
//    target's section too: a bar's round section, not the posts below it;
//  - waist: an upright part at the source's waist, the band where it narrows between two wider
//    parts (a drill's grip between battery and housing, waist_band.h), is kept inside the
//    target's waist: an end proportions put beyond it is moved to it. It is only ever narrowed,
//    and its ends still count as unmeasured (the fit prediction shortens them): a waist's ends are
//    where it widens, which a trigger guard blurs (the cordless drill's lies 11 mm above its
//    labelled grip). By proportions that drill's taller battery put its grip 33 mm low;
//  - openings: a part that reaches the source's top with the source hollow under it (a mug's
//    mouth) takes the footprint of the target's hollow region under its mapped centre, found by
//    downward rays; it then counts as measured.
//
// The alternative that assumes less, a registration of source to target with the parts carried
// as labels (part_registration.h, registeredPartPrior), was measured against these rules on the
// bundled and trial objects and placed the task's parts worse where the target differs from the
// source in more than proportion (a bar's second post, a drill's grip): the rules stay the
// default (docs/method.md, Rank).
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/object_model.h"
#include "core/mesh/waist_band.h"

namespace semgrasp {

// How one source part is carried over beyond its box's proportions.
struct PartFit {
  int parent = -1;     // the part it lies inside (index), or -1
  int axis = 0;        // its long axis in the parts frame
  bool toMin = false;  // it ends where the source's surface ends, at the low end of `axis`
  bool toMax = false;  // ... at the high end
  int fromSupport = 0;  // -1: its low end is the high edge of the support beneath it; +1: its high end the low edge
  bool hollow = false;  // an opening: it reaches the top and the source is hollow under it (hollow_opening.h)
  bool section = false;  // a lying part drawn as wide as its solid: its width is measured on a symmetric target
  std::optional<SectionCut> waist;  // the part is the source's waist, cut and measured so (waist_band.h)
};

struct PartPrior {
  std::vector<PartRegion> parts;  // in the parts frame (canonical: z up, table z = 0)
  std::vector<PartFit> fits;      // one per part for a source prior; empty: proportions alone
  Eigen::AlignedBox3d bounds;     // of the object the parts were drawn on, parts frame
  std::array<bool, 2> symmetric{true, true};  // that object is mirror-symmetric along x, along y
  bool onTarget = false;          // the target's own parts: `frame` is known, nothing is mapped
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // world (posed target) from parts frame, when onTarget
  // Carried over by registering the source's surface to the target's (part_registration.h)
  // instead of by the rules; `surface` is the source's mesh.
  bool registered = false;
  TriangleMesh surface;

  bool empty() const { return parts.empty(); }
};

// The source object's parts, bounds, symmetry and fits (an empty prior when it has no parts).
PartPrior sourcePartPrior(const ObjectModel& source);

// The same parts carried over by registration (plan --registered-parts).
PartPrior registeredPartPrior(const ObjectModel& source);

// A point of the source's frame at the same bounding-box proportions in the target's.
Eigen::Vector3d mapByProportions(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& from, const Eigen::AlignedBox3d& to);

// The parts on the posed target: `frame` is world-from-parts. For a source prior, `headingDeg` is
// the estimated heading: the target is turned back by it, measured, and each part carried over.
struct PlacedParts {
  std::vector<PartRegion> parts;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  Eigen::AlignedBox3d bounds;  // the target's bounding box in the parts frame
  std::array<bool, 2> centred{false, false};  // parts were centred on x, on y (mirror-symmetric target)
  // Per part: both its ends along its long axis were measured on the target (the ends rule), or
  // it lies in a part whose were; empty for the target's own parts.
  std::vector<bool> measured;
  // Per part: its long axis, the source part's (proportions can stretch another side of the box
  // past it: the cordless drill's side handle widens its box, and its grip's, in y); empty for
  // the target's own parts, whose boxes say it.
  std::vector<int> axes;
  // Per part, where a search aimed at it aims (parts frame): its box's centre, except the height
  // of a lying part (long axis horizontal), which is that of the target's solid in the box. Its
  // box's height was sized by the source's part (a lever's arm with its curled tip), so may hold
  // empty space on a thinner target part; the box centre's height where no solid is inside.
  std::vector<Eigen::Vector3d> aims;

  // The world point a search aimed at part `name` aims at; none for an unknown name.
  std::optional<Eigen::Vector3d> aimAt(const std::string& name) const;
};
PlacedParts placeParts(const PartPrior& prior, const TriangleMesh& posedTarget, double headingDeg);

}  // namespace semgrasp
