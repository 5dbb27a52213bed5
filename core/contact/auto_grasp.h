#pragma once
// Closing the hand as the real Barrett does. From a pre-grasp (wrist pose + DOF values), every
// closing DOF drives its joints until a link touches: when the proximal link stops, the distal
// keeps closing alone (breakaway); a touching distal link stops its finger; joint limits stop too.
// Motion is in steps that move no point of a moving link more than maxStepMotion (a bound from
// the joint-to-link distances, not an estimate), each checked for collision with FCL; a step
// that touches is bisected until the touch is located within contactTolerance of surface travel,
// and the finger stops on the free side. So no link ends inside the object, and an object part
// thinner than maxStepMotion is the only thing a finger could step over.
#include <string>
#include <vector>

#include "core/contact/grasp_world.h"

namespace semgrasp {

struct Contact {
  int link = -1;
  std::string linkName;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   // on the object surface, object frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();    // unit, into the object (the hand's force)
  Eigen::Vector3d handPoint = Eigen::Vector3d::Zero();  // the link's nearest point, object frame
  double gap = 0.0;                                     // metres between the two
  bool table = false;                                   // touching the table, not the object
};

struct AutoGraspParams {
  double maxStepMotion = 2.0e-3;    // metres of surface travel per closing step
  double contactTolerance = 2.0e-5; // metres: where the first touch is located to
  double detectDistance = 1.0e-3;   // surface points closer than this are contacts
  double clusterRadius = 0.006;     // points of one contact patch closer than this are one contact
  int maxStepsPerFinger = 500;
};

struct FingerOutcome {
  std::string dof;
  std::string stoppedBy;  // "contact", "proximal contact, distal contact", "joint limit", "start collision"
  int steps = 0;
};

struct GraspResult {
  HandState state;                          // final joint values
  std::vector<Contact> contacts;            // object contacts (table contacts listed separately)
  std::vector<Contact> tableContacts;
  std::vector<std::string> startCollisions; // links colliding at the pre-grasp: reported, not fixed
  std::vector<std::string> startObstacles;  // for each: "object" or "table"
  std::vector<FingerOutcome> fingers;
  double seconds = 0.0;
};

GraspResult autoGrasp(const GraspWorld& world, const HandState& pregrasp, const AutoGraspParams& params = {});

// Contacts of a hand state: every link sample within detectDistance of the object, clustered per
// link, each at the object-side closest point with the normal from the hand point to it.
std::vector<Contact> findContacts(const GraspWorld& world, const HandState& state, const AutoGraspParams& params,
                                  std::vector<Contact>* tableContacts = nullptr);

// Translate the hand along its approach axis (+z of the root link) until a link comes within
// `gap` of the object, at most `maxTravel`. Returns the travel; `touched` says whether it stopped on
// contact.
double approachToContact(const GraspWorld& world, HandState& state, double maxTravel, double gap, bool* touched);

}  // namespace semgrasp
