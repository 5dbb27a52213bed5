#pragma once
// The desktop app's main window: a view over three windowless sessions, which hold every decision
// and are tested without it. GraspSession has the object, the hand and its outcome; MapDocument
// the map, its source object and world, its file, undo, autosave and a map being built;
// PlanSession the planning target, plan and search jobs, their results and Accept; FrameSession
// a sensor's depth frame and the estimate from it. The window
// draws them (the 3-D scene in the centre, the panels in a dock column on the right, the
// counterpart of a plan beside the scene as the paper's Fig. 14: sources on the left), asks the
// person (file choosers, questions) and turns clicks into session calls.
#include <QMainWindow>
#include <memory>
#include <string>

#include "app/session/grasp_session.h"
#include "app/session/frame_session.h"
#include "app/session/map_document.h"
#include "app/session/plan_session.h"
#include "core/database/grasp_database.h"
#include "core/hand/hand_model.h"
#include "core/map/affordance_map.h"
#include "core/map/map_builder.h"
#include "core/mesh/object_model.h"
#include "core/mesh/object_setup.h"

class QAction;
class QDockWidget;
class QImage;
class QLabel;
class QMenu;
class QProgressBar;
class QSettings;
class QSplitter;
class QPushButton;
class QUndoStack;

namespace semgrasp::widgets {
class DatabasePanel;
class FeaturePages;
class FrameEstimateWindow;
class ObjectPanel;
class PartsEditor;
class GraspListPanel;
class PlanningPanel;
class ViewDetail;
class ViewSphereBrowser;
class ViewSphere3D;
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

  // The sessions the window shows, for scripts and tests. What they hold (the object and the
  // hand's state, the map and its file, the plan's report) and their waits are read from them;
  // the window's own methods are the ones that also draw or ask.
  GraspSession* session() const { return session_; }
  MapDocument* document() const { return doc_; }
  PlanSession* planSession() const { return plans_; }
  FrameSession* frameSession() const { return frames_.get(); }
  QString lastError() const { return lastError_; }  // why the last call that returned false failed

  // Objects (main_window_object.cpp): any key loadAnyObject takes; a bare mesh too large to be in
  // metres opens in the first unit that fits. On bad input: false, a message box unless `quiet`
  // (the message is in lastError() either way), and the session as it was.
  bool openObject(const QString& nameOrPath, bool quiet = false);
  // A bare mesh's class, scale and upright rotation: the session object is set up again.
  bool applyObjectSetup(const ObjectSetup& setup);
  bool saveObjectTo(const QString& modelsDir);  // as modelsDir/objects/<name>/object.json
  // The person's own object's part regions (kept when it is saved); bundled objects refuse.
  bool setObjectParts(const std::vector<PartRegion>& parts);

  // The map (main_window_authoring.cpp) and its file. If an autosave newer than the map exists, it
  // is loaded instead when `recover` (a person is asked unless quiet). Same error rules as openObject.
  // Saving and the autosave are the document's (MapDocument::save, writeAutosave), closing the hand
  // the session's (GraspSession::close): the window shows what they say.
  bool openMap(const QString& path, bool quiet = false, bool recover = false);
  // Authors the closed grasp under `label`. False (with lastError) if there is no closed grasp,
  // no map, or the grasp fails its checks; the map is then unchanged.
  bool authorCurrentGrasp(const QString& label);
  bool showAuthoredGrasp(int row);  // row `row` of the grasp list, on the source, its entry selected
  // The view sphere: show an entry's depth view and feature; put the hand on its direction.
  void selectEntry(long entry);
  void snapHandToEntry(long entry);

  // Building a map of the session object (main_window_maps.cpp): the document builds it on a
  // worker thread, with progress and Cancel in the status bar. The new map becomes the document's, unsaved.
  void startMapBuild(const MapBuildParams& params);

  // Planning (main_window_planning.cpp): the panel shows the PlanSession's progress and ranked
  // results; showResult puts the target and the grasp in the 3-D view; acceptResult stores it in
  // the grasp database. A target is any key PlanSession::openTarget takes; false (lastError) when
  // it cannot be loaded.
  bool setPlanTarget(const QString& nameOrPath);
  // Both plan and search on the target turned by the panel's yaw (PlanSession::setTargetYawDeg).
  // With `frame`, step 2 is that frame's estimate (PlanSession::startPlan).
  void startPlanning(const QString& target, const QString& task, const std::optional<FrameStep>& frame = std::nullopt);
  // The ceiling on the target (swept in its own frame on PlanSession::setSearchParams' grid, shown
  // turned by the yaw): its fitting grasps are reviewed and accepted like planned ones.
  void startSearch(const QString& target, const QString& task);
  bool showResult(int rank);
  // Step 2 of the last plan (main_window_approach.cpp, the panel's "Step 2…"): the target's live
  // feature beside the chosen entry's, with their chi-square, in a window at a readable size.
  // False (lastError) when the last job was no plan.
  bool showApproach();
  QString compareCaption() const;  // above the view beside the session's; empty while it is hidden
  // Step 2 from a sensor's depth frame (main_window_frame.cpp, the panel's "Estimate from a depth
  // image…"): a window asks for the frame and shows the FrameSession's estimate, which both view
  // spheres mark (its entry selected). estimateFromFrame reads the window's inputs as its
  // Estimate button does: false (lastError, said in the window) when the frame cannot be read or
  // cut or there is no map, the last estimate kept. planFromFrame plans the panel's target and
  // task from the last estimate, as the window's "Plan from this frame" does, the panel's yaw set
  // to the window's (the frame's heading unless the person changed it).
  void showFrameWindow();
  bool estimateFromFrame();
  bool planFromFrame();
  bool acceptResult(int rank);
  void setDatabasePath(const QString& path);  // where Accept stores, shown in the database panel
  // Shows a stored grasp on its object (as the database holds it: the target's own frame).
  bool previewGrasp(const DbGrasp& grasp);

  // Pictures and layout (main_window_docks.cpp, main_window_menus.cpp).
  bool saveScreenshot(const QString& path);   // the whole window, as a person sees it
  bool saveViewPicture(const QString& path);  // the session's 3-D view alone, at its size
  // The docks as they first open (View > Restore the default layout), and all of them out of the
  // way and back (View > Panels, Ctrl+Shift+F).
  void applyDefaultLayout();
  void setPanelsShown(bool shown);
  void fitView();  // View > Fit view (F): the 3-D views frame the object, the hand and the contacts

  // Settings (main_window_settings.cpp): restored on construction, saved on close.
  QStringList recentFiles() const;             // newest first: maps and meshes by absolute path, bundled names
  void noteRecent(const QString& nameOrPath);  // after a person opened it
  bool openRecent(const QString& nameOrPath);
  void saveSettings() const;

  // The widgets, for the tests.
  widgets::SceneView* sceneView() const { return scene_; }
  widgets::SceneView* compareView() const { return compare_; }
  widgets::HandPanel* handPanel() const { return handPanel_; }
  widgets::TactilePanel* tactilePanel() const { return tactile_; }
  widgets::GraspListPanel* graspList() const { return grasps_; }
  widgets::ViewSphereBrowser* viewSphere() const { return sphere_; }
  widgets::ViewSphere3D* viewSphere3d() const { return sphere3d_; }
  widgets::ViewDetail* viewDetail() const { return detail_; }
  widgets::PlanningPanel* planningPanel() const { return planning_; }
  widgets::DatabasePanel* databasePanel() const { return database_; }
  widgets::ObjectPanel* objectPanel() const { return objectPanel_; }
  widgets::PartsEditor* partsEditor() const { return partsEditor_; }
  widgets::FeaturePages* approachWindow() const { return approach_; }  // null until first shown
  widgets::FrameEstimateWindow* frameWindow() const { return frameWindow_; }  // null until first shown

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  // What the sessions hold, drawn.
  void showOutcome();      // the hand's state and outcome in every view and panel
  void showObject();       // the session's new object in the views, the tasks and the title
  void mapChanged();       // after any edit: the grasp list, the map's views, the title
  void refreshMapViews();  // view sphere, detail and planning choices after a map change
  void mapBuilt();         // the document's build ended: the new map, or why there is none
  void planFinished();     // the plan session's report (or why there is none) in the panel
  void showFramePlanEnabled();  // the frame window's "Plan from this frame": an estimate and no job
  void updateCompare();    // the counterpart beside the session's view (main_window_compare.cpp)
  void updateTitle();
  bool haveObject();  // else false, with lastError saying to open one
  bool notTurnedResult();  // else false, with lastError saying the object is a plan's target shown turned
  bool savePng(const QImage& image, const QString& path);  // atomically
  // Asking the person: file choosers and dialogs behind the menus and panels.
  void chooseObject();
  void chooseMap();
  void chooseMapBuild();
  void chooseSaveMapAs();
  void chooseSaveObject();
  void chooseTarget(bool folder);  // "Open target…": a file (mesh, object.json) or an object folder
  void choosePicture(bool viewOnly);
  QString dialogDir() const;  // where file dialogs start: the folder of the last file chosen
  void noteDialogFile(const QString& file);
  // Built once by the constructor (main_window_docks.cpp, main_window_menus.cpp, main_window_settings.cpp).
  void buildDocks();
  void connectDocks();
  void buildMenus();
  QDockWidget* addDock(const QString& title, const char* name, QWidget* widget, Qt::DockWidgetArea area);
  void restoreSettings();
  void restorePlanningSettings(const QSettings& s);  // the panel's target, yaw and task
  void rebuildRecentMenu();

  // The default layout's dock column: as narrow as the hand panel allows (about 520 px), so the
  // 3-D views keep two thirds of a 1600 px window; its height shared by the tabs, tactile, grasps.
  static constexpr int kPanelsPx = 520, kTabbedPanelsPx = 560, kTactilePx = 200, kGraspListPx = 190;

  std::shared_ptr<const HandModel> hand_;
  // The sessions (children).
  GraspSession* session_ = nullptr;
  MapDocument* doc_ = nullptr;
  PlanSession* plans_ = nullptr;
  std::unique_ptr<FrameSession> frames_;
  // The 3-D views: the session's and its plan counterpart (main_window_compare.cpp).
  QSplitter* views_ = nullptr;
  widgets::SceneView* scene_ = nullptr;
  widgets::SceneView* compare_ = nullptr;
  QLabel* mainLabel_ = nullptr;
  QLabel* compareLabel_ = nullptr;
  std::string compareObject_;  // name@hash of what the compare view holds: its camera stays while it does
  // The panels.
  widgets::HandPanel* handPanel_ = nullptr;
  widgets::TactilePanel* tactile_ = nullptr;
  widgets::GraspListPanel* grasps_ = nullptr;
  widgets::ViewSphereBrowser* sphere_ = nullptr;
  widgets::ViewSphere3D* sphere3d_ = nullptr;
  widgets::ViewDetail* detail_ = nullptr;
  widgets::PlanningPanel* planning_ = nullptr;
  widgets::DatabasePanel* database_ = nullptr;
  widgets::ObjectPanel* objectPanel_ = nullptr;
  widgets::PartsEditor* partsEditor_ = nullptr;
  widgets::FeaturePages* approach_ = nullptr;  // a child window: step 2 of the last plan, view by view
  widgets::FrameEstimateWindow* frameWindow_ = nullptr;  // a child window: step 2 from a depth frame
  QProgressBar* mapProgress_ = nullptr;
  QPushButton* mapCancel_ = nullptr;
  // The menus' state.
  QAction* partsAction_ = nullptr;
  QAction* compareAction_ = nullptr;  // View > Plan counterpart beside the view
  QAction* wristAction_ = nullptr;
  QAction* panelsAction_ = nullptr;  // View > Panels: off collapses every dock, on brings them back
  QStringList hiddenPanels_;         // the docks that Panels off hid
  QMenu* recentMenu_ = nullptr;
  QString lastError_;
};

}  // namespace semgrasp::app
