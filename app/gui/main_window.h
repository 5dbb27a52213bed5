#pragma once
// The desktop app's main window: the 3-D scene in the centre, the hand panel on the right, the
// tactile readout below. It owns the session (object, hand, hand state) and keeps every view in
// step with it: moving a slider redraws the hand, its contacts, the tactile cells and epsilon at
// once; the wrench-space volume (a full convex hull, about 0.1 s) follows from a worker thread.
#include <QMainWindow>
#include <QThreadPool>
#include <memory>

#include "core/contact/grasp_world.h"
#include "core/grasp/grasp_outcome.h"
#include "core/hand/hand_model.h"
#include "core/mesh/object_model.h"

namespace semgrasp::widgets {
class HandPanel;
class SceneView;
class TactilePanel;
}  // namespace semgrasp::widgets

namespace semgrasp::app {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(std::shared_ptr<const HandModel> hand, QWidget* parent = nullptr);
  ~MainWindow() override;

  // A bundled object's name or a mesh file. On bad input: false, a message box unless `quiet`
  // (then the message is in lastError()), and the session as it was.
  bool openObject(const QString& nameOrPath, bool quiet = false);
  bool saveScreenshot(const QString& path);  // the whole window, as a person sees it
  QString lastError() const { return lastError_; }

  // The session, for the views and the tests.
  const ObjectModel* object() const { return object_.get(); }
  const HandState& handState() const { return state_; }
  const GraspOutcome& outcome() const { return outcome_; }
  void setHandState(const HandState& state);  // moves the hand and re-evaluates it
  void closeHand();                           // auto-grasp from the current state
  void openHand();                            // back to the pre-grasp the last close started from

  widgets::SceneView* sceneView() const { return scene_; }
  widgets::HandPanel* handPanel() const { return handPanel_; }
  widgets::TactilePanel* tactilePanel() const { return tactile_; }

 private:
  void evaluate();       // outcome_ from state_ (epsilon, no volume), then every view
  void scheduleVolume(); // the volume of outcome_'s contacts, off the GUI thread
  void showOutcome();
  void placeHandAtStart();
  void chooseObject();
  void chooseScreenshot();

  std::shared_ptr<const HandModel> hand_;
  std::unique_ptr<ObjectModel> object_;
  std::shared_ptr<const GraspWorld> world_;  // shared with volume jobs still running
  HandState state_, beforeClose_;
  GraspOutcome outcome_;
  GraspEvalParams params_;
  widgets::SceneView* scene_ = nullptr;
  widgets::HandPanel* handPanel_ = nullptr;
  widgets::TactilePanel* tactile_ = nullptr;
  QString lastError_;
  QThreadPool pool_;       // volume jobs; waited for on destruction
  unsigned generation_ = 0;  // a volume result is shown only for the state it was asked for

 public:
  bool volumePending() const { return volumePending_; }

 private:
  bool volumePending_ = false;
};

}  // namespace semgrasp::app
