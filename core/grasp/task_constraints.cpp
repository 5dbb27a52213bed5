#include "core/grasp/task_constraints.h"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "core/common/error.h"

namespace semgrasp {

namespace {

constexpr double kSlack = 0.005;  // contacts this close to a part's box count as on it
constexpr double kShortfallPerMetre = 10.0;  // shortfall: 1 per unmet condition, plus this per metre off

const PartRegion& needPart(const ObjectModel& o, const std::string& name, const std::string& task) {
  const PartRegion* p = o.part(name);
  if (p == nullptr) throw InvalidArgument("task " + task + " needs the part '" + name + "', which " + o.info.name + " lacks");
  return *p;
}

bool inBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p, double slack) {
  return (p.array() >= box.min().array() - slack).all() && (p.array() <= box.max().array() + slack).all();
}

// Fingers by their link names' DOF: every link driven by a closing DOF belongs to that finger.
std::set<std::string> fingersTouching(const HandModel& hand, const std::vector<Contact>& contacts, bool* palm) {
  std::set<std::string> fingers;
  *palm = false;
  for (const Contact& c : contacts) {
    if (c.link == 0) {
      *palm = true;
      continue;
    }
    for (const HandDof& dof : hand.dofs()) {
      if (!dof.closes) continue;
      for (int j : dof.joints)
        if (hand.joints()[static_cast<size_t>(j)].childLink == c.link) fingers.insert(dof.name);
    }
    // Knuckles (spread links) belong to no closing DOF: count them with the palm side.
  }
  return fingers;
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
  r.detail = os.str();
  return r;
}

}  // namespace

std::vector<std::string> tasksOfClass(const std::string& objectClass) {
  if (objectClass == "mug") return {"pour-water"};
  if (objectClass == "phone") return {"answer-call"};
  if (objectClass == "handle") return {"pull-push", "push-sideways"};
  if (objectClass == "drill") return {"hold-and-drill"};
  return {};
}

std::vector<std::string> partsOfTask(const std::string& task) {
  if (task == "pour-water") return {"opening"};
  if (task == "answer-call" || task == "hold-and-drill") return {"grip"};
  if (task == "pull-push" || task == "push-sideways") return {"grip", "grip_mid"};
  return {};
}

bool taskCheckable(const std::string& task, const ObjectModel& object) {
  const auto parts = partsOfTask(task);
  return !parts.empty() && std::all_of(parts.begin(), parts.end(), [&](const std::string& n) { return object.part(n) != nullptr; });
}

std::string taskTargetPart(const std::string& task) {
  if (task == "answer-call" || task == "hold-and-drill") return "grip";
  if (task == "pull-push" || task == "push-sideways") return "grip_mid";
  return "";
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
  if (task == "pour-water") {
    const PartRegion& opening = needPart(object, "opening", task);
    // The opening's footprint, from its bottom upward without limit: nothing of the hand may be there.
    Eigen::AlignedBox3d column = opening.box;
    column.max().z() = std::numeric_limits<double>::infinity();
    const auto poses = hand.linkPoses(state);
    int inside = 0;
    double depth = 0.0;  // how far in from the column's side the deepest vertex is, metres
    std::string first;
    for (size_t l = 0; l < poses.size(); ++l) {
      bool over = false;
      for (const auto& v : hand.links()[l].mesh.vertices) {
        const Eigen::Vector3d p = poses[l] * v;
        if (!inBox(column, p, 0.0)) continue;
        over = true;
        depth = std::max(depth, std::min({p.x() - column.min().x(), column.max().x() - p.x(), p.y() - column.min().y(),
                                          column.max().y() - p.y()}));
      }
      if (over && inside++ == 0) first = hand.links()[l].name;
    }
    ConstraintCheck r;
    r.ok = inside == 0;
    r.shortfall = r.ok ? 0.0 : static_cast<double>(inside) / static_cast<double>(std::max<size_t>(1, poses.size())) +
                                   kShortfallPerMetre * depth;
    r.detail = r.ok ? "no hand link over the opening" : std::to_string(inside) + " links over the opening (" + first + ")";
    return r;
  }
  if (task == "answer-call") return contactsOn(needPart(object, "grip", task), contacts);
  if (task == "hold-and-drill") return contactsOn(needPart(object, "grip", task), contacts);
  // Handle tasks: where, then how. "At the mid-point": every contact on the grip and the grasp's
  // centre (the mean contact) in the grip's middle third. All contacts inside the middle third
  // would be unreachable: the Barrett's fingers 1 and 2 alone span 75 mm along a bar.
  const PartRegion& grip = needPart(object, "grip", task);
  const PartRegion& mid = needPart(object, "grip_mid", task);
  bool palm = false;
  const auto fingers = fingersTouching(hand, contacts, &palm);
  ConstraintCheck where = contactsOn(grip, contacts);
  if (!contacts.empty()) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Contact& c : contacts) centre += c.position;
    centre /= static_cast<double>(contacts.size());
    const bool centred = inBox(mid.box, centre, kSlack);
    where.ok = where.ok && centred;
    where.shortfall += centred ? 0.0 : 1.0;
    std::ostringstream os;
    os << ", centre (" << std::fixed << std::setprecision(3) << centre.x() << ", " << centre.y() << ", " << centre.z() << ") "
       << (centred ? "in" : "outside") << " the " << mid.name;
    where.detail += os.str();
  }
  ConstraintCheck r;
  if (task == "pull-push") {
    r.ok = where.ok && palm && fingers.size() == 3;
    r.shortfall = where.shortfall + (palm ? 0.0 : 1.0) + static_cast<double>(3 - std::min<size_t>(3, fingers.size())) / 3.0;
    r.detail = where.detail + (palm ? ", palm touches" : ", palm does not touch") + ", " + std::to_string(fingers.size()) +
               " fingers touch (power grasp needs the palm and 3)";
  } else {
    r.ok = where.ok && !palm && !fingers.empty();
    r.shortfall = where.shortfall + (palm ? 1.0 : 0.0) + (fingers.empty() ? 1.0 : 0.0);
    r.detail = where.detail + (palm ? ", palm touches" : ", palm free") + ", " + std::to_string(fingers.size()) +
               " fingers touch (hook grasp: fingers, no palm)";
  }
  return r;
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
