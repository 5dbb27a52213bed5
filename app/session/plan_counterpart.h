#pragma once
// What the view beside the session's shows (the paper's Fig. 14), decided without a window: the
// counterpart of the session object in the last plan. On the result's target, the exemplar it came
// from on the source (a search's grasp has none: the source alone); on the source, the target with
// the result being shown (or the target alone before a plan). Sources sit on the left.
#include <QString>
#include <optional>
#include <vector>

#include "core/contact/auto_grasp.h"
#include "core/hand/hand_model.h"
#include "core/mesh/object_model.h"

namespace semgrasp::app {

class GraspSession;
class MapDocument;
class PlanSession;

struct Counterpart {
  const ObjectModel* object = nullptr;  // what to show beside (owned by the document or the plan); null: nothing
  std::optional<HandState> hand = {};   // the exemplar's or the result's grasp on it, when there is one
  std::vector<Contact> contacts = {};
  bool onLeft = false;          // the counterpart is the source
  QString caption = {};         // above the counterpart
  QString sessionCaption = {};  // above the session's own view
  QString error = {};           // a corrupt exemplar record: nothing beside, and why
};

// `enabled`: the person wants the counterpart (View > Plan counterpart); the session's caption
// is given either way.
Counterpart counterpartOf(const GraspSession& session, const MapDocument& doc, const PlanSession& plans, bool enabled);

}  // namespace semgrasp::app
