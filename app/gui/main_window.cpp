#include "app/gui/main_window.h"

#include <QBuffer>
#include <QCloseEvent>
#include <QPushButton>
#include <QUndoStack>
#include <QLabel>
#include <QProgressBar>
#include <QScreen>
#include <QStandardPaths>
#include <QSplitter>
#include <QVBoxLayout>
#include <QDockWidget>
#include <QFileInfo>
#include <QMessageBox>
#include <QStatusBar>
#include <algorithm>

#include "core/planning/search_report.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/contact/grasp_placement.h"
#include "app/gui/worker_job.h"
#include "widgets/database_panel.h"
#include "widgets/hand_panel.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"

namespace semgrasp::app {

MainWindow::MainWindow(std::shared_ptr<const HandModel> hand, QWidget* parent) : QMainWindow(parent), hand_(std::move(hand)) {
  setWindowTitle("SemGrasp");
  pool_.setMaxThreadCount(1);
  searchParams_ = tableCeilingSweep();
  // The session's view, and beside it the plan's counterpart (main_window_compare.cpp).
  views_ = new QSplitter(Qt::Horizontal, this);
  auto captioned = [this](QLabel*& label, const char* name) {
    auto* box = new QWidget(views_);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    label = new QLabel(box);
    label->setObjectName(QString(name) + "Caption");
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // a long caption must not widen the window
    label->setWordWrap(true);
    auto* view = new widgets::SceneView(box);
    view->setObjectName(name);
    view->setHand(hand_);
    layout->addWidget(label);
    layout->addWidget(view, 1);
    return view;
  };
  scene_ = captioned(mainLabel_, "sessionView");
  compare_ = captioned(compareLabel_, "compareView");
  views_->addWidget(scene_->parentWidget());
  views_->addWidget(compare_->parentWidget());
  compare_->parentWidget()->hide();  // until there is a counterpart to show
  setCentralWidget(views_);
  buildDocks();
  jobPoll_ = new QTimer(this);
  jobPoll_->setInterval(50);
  connect(jobPoll_, &QTimer::timeout, this, &MainWindow::pollJobs);
  mapProgress_ = new QProgressBar(this);
  mapProgress_->setObjectName("mapProgress");
  mapProgress_->setRange(0, 1000);
  mapProgress_->setMaximumWidth(220);
  mapProgress_->setFormat("map %p%");
  mapCancel_ = new QPushButton("Cancel", this);
  mapCancel_->setObjectName("cancelMapBuild");
  statusBar()->addPermanentWidget(mapProgress_);
  statusBar()->addPermanentWidget(mapCancel_);
  mapProgress_->hide();
  mapCancel_->hide();
  connect(mapCancel_, &QPushButton::clicked, this, &MainWindow::cancelMapBuild);
  setDatabasePath(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/grasps.db");
  undo_ = new QUndoStack(this);
  connect(undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
  autosave_ = new QTimer(this);
  autosave_->setSingleShot(true);
  autosave_->setInterval(3000);  // a few seconds after the last edit
  connect(autosave_, &QTimer::timeout, this, &MainWindow::writeAutosave);
  connectDocks();  // after the undo stack: grasp edits go through it
  buildMenus();
  state_ = hand_->stateFromDofs(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand_->dofs().size())));
  statusBar()->showMessage("Open an object (File > Open) to begin");
  // Room for the session's view and its plan counterpart side by side, within the screen.
  const QRect screenRect = screen()->availableGeometry();
  resize(std::min(1600, screenRect.width()), std::min(1000, screenRect.height()));
  resizeDocks({findChild<QDockWidget*>("viewSphere"), findChild<QDockWidget*>("hand")}, {340, 430}, Qt::Horizontal);  // the 3-D view keeps the most room
  restoreSettings();
}

MainWindow::~MainWindow() {
  cancelPlanning();
  waitForPlanning(60000);
  pool_.waitForDone();
  // The undo stack (a child) dies after our members and signals cleanChanged as it goes.
  undo_->disconnect(this);
  autosave_->stop();
}

bool MainWindow::openObject(const QString& nameOrPath, bool quiet) {
  try {
    adoptObject(loadAnyObject(nameOrPath.toStdString()));
  } catch (const std::exception& e) {
    if (openMeshInOtherUnits(nameOrPath)) return true;
    lastError_ = QString::fromStdString(e.what());
    if (!quiet) QMessageBox::warning(this, "Cannot open the object", lastError_);
    return false;
  }
  return true;
}

void MainWindow::placeHandAtStart() {
  // As `semgrasp grasp --approach 20,180 --roll 90`: palm toward the object, fingers open, in contact.
  placeHandOn({20.0, 180.0});
}

void MainWindow::placeHandOn(const ViewDirection& dir) {
  const Eigen::AlignedBox3d box = object_->mesh.bounds();
  const double radius = 0.5 * box.diagonal().norm();
  HandState s = hand_->stateFromDofs(wristOnViewSphere(*hand_, box.center(), dir, radius + 0.12, M_PI / 2),
                                     Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hand_->dofs().size())));
  approachToContact(*world_, s, radius + 0.12, 0.5e-3, nullptr);
  beforeClose_ = s;
  setHandState(s);
}

void MainWindow::setHandState(const HandState& state) {
  state_ = state;
  closed_ = false;
  evaluate();
}

void MainWindow::evaluate() {
  if (world_) {
    GraspEvalParams live = params_;
    live.quality.computeVolume = false;
    outcome_ = evaluateState(*world_, state_, live);
  }
  showOutcome();
  scheduleVolume();
}

void MainWindow::scheduleVolume() {
  const unsigned generation = ++generation_;
  volumePending_ = world_ && outcome_.quality.epsilon > 0.0;
  if (!volumePending_) return;
  pool_.clear();  // a queued job for an older state is no longer wanted
  pool_.start([this, generation, world = world_, contacts = outcome_.grasp.contacts, params = params_] {
    const GraspQuality q = contactQuality(*world, contacts, params);
    QMetaObject::invokeMethod(
        this,
        [this, generation, q] {
          if (generation != generation_) return;  // the hand moved on meanwhile
          outcome_.quality.volume = q.volume;
          volumePending_ = false;
          handPanel_->setQuality(outcome_.quality.epsilon, q.volume, QString::fromStdString(outcome_.quality.reason));
        },
        Qt::QueuedConnection);
  });
}

void MainWindow::showOutcome() {
  scene_->setHandState(state_);
  scene_->setContacts(world_ ? outcome_.grasp.contacts : std::vector<Contact>{}, params_.friction);
  if (world_) tactile_->setReadings(outcome_.tactile);
  handPanel_->setDofs(hand_->dofsOf(state_));
  handPanel_->setWrist(state_.wrist);
  handPanel_->setQuality(outcome_.quality.epsilon, outcome_.quality.volume, QString::fromStdString(outcome_.quality.reason));
}

void MainWindow::closeHand() {
  if (!world_) return;
  beforeClose_ = state_;
  outcome_ = closeAndEvaluate(*world_, state_, params_);
  state_ = outcome_.grasp.state;
  ++generation_;  // the close computed the volume itself
  volumePending_ = false;
  closed_ = true;
  showOutcome();
  statusBar()->showMessage(QString("closed: %1 contacts, epsilon %2").arg(outcome_.grasp.contacts.size()).arg(outcome_.quality.epsilon, 0, 'f', 4));
}

void MainWindow::openHand() { setHandState(beforeClose_); }

bool MainWindow::saveScreenshot(const QString& path) { return savePng(grab().toImage(), path); }

bool MainWindow::saveViewPicture(const QString& path) { return savePng(scene_->renderToImage(), path); }

bool MainWindow::savePng(const QImage& image, const QString& path) {
  // Encoded in memory, then written as every other file is (atomically, kill-safe).
  QByteArray png;
  QBuffer buffer(&png);
  if (image.isNull() || !buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG")) {
    lastError_ = "cannot encode the picture " + path;
    return false;
  }
  try {
    writeFileAtomically(path.toStdString(), std::string_view(png.constData(), static_cast<size_t>(png.size())));
  } catch (const std::exception& e) {
    lastError_ = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

void MainWindow::updateTitle() {
  QString t = "SemGrasp";
  if (object_) t += " — " + QString::fromStdString(object_->info.name);
  if (map_) t += " — " + (mapPath_.isEmpty() ? QString("new map") : QFileInfo(mapPath_).fileName()) + (mapModified() ? " *" : "");
  setWindowTitle(t);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (mapModified()) {
    const QString name = mapPath_.isEmpty() ? QString("the new map") : QFileInfo(mapPath_).fileName();
    const auto answer = QMessageBox::question(this, "Unsaved changes", "Save the changes to " + name + "?",
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save && mapPath_.isEmpty()) chooseSaveMapAs();
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && (mapPath_.isEmpty() || !saveMapFile()))) {
      event->ignore();
      return;
    }
    // Discard keeps the autosave, so a regretted discard can still be recovered.
  }
  saveSettings();
  event->accept();
}

void MainWindow::setDatabasePath(const QString& path) {
  databasePath_ = path;
  database_->setDatabase(path);
}

}  // namespace semgrasp::app
