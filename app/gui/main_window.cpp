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
#include <cmath>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "widgets/database_panel.h"
#include "widgets/hand_panel.h"
#include "widgets/planning_panel.h"
#include "widgets/scene_view.h"
#include "widgets/tactile_panel.h"
#include "widgets/view_sphere_3d.h"

namespace semgrasp::app {

MainWindow::MainWindow(std::shared_ptr<const HandModel> hand, QWidget* parent) : QMainWindow(parent), hand_(std::move(hand)) {
  setWindowTitle("SemGrasp");
  session_ = new GraspSession(hand_, this);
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
  plans_ = new PlanSession(hand_, this);
  frames_ = std::make_unique<FrameSession>();
  connect(plans_, &PlanSession::progressed, planning_, &widgets::PlanningPanel::setProgress);
  connect(plans_, &PlanSession::finished, this, &MainWindow::planFinished);
  doc_ = new MapDocument(this);
  connect(doc_, &MapDocument::modifiedChanged, this, [this] { updateTitle(); });
  connect(doc_, &MapDocument::changed, this, &MainWindow::mapChanged);
  connect(doc_, &MapDocument::autosaveFailed, this,
          [this](const QString& why) { statusBar()->showMessage("autosave failed: " + why); });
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
  connect(mapCancel_, &QPushButton::clicked, this, [this] {
    doc_->cancelBuild();
    mapCancel_->setEnabled(false);  // the worker stops at its next view
  });
  connect(doc_, &MapDocument::buildProgressed, this,
          [this](double fraction) { mapProgress_->setValue(static_cast<int>(std::lround(1000.0 * fraction))); });
  connect(doc_, &MapDocument::buildEnded, this, &MainWindow::mapBuilt);
  setDatabasePath(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/grasps.db");
  connectDocks();  // after the undo stack: grasp edits go through it
  buildMenus();
  connect(session_, &GraspSession::changed, this, &MainWindow::showOutcome);
  connect(session_, &GraspSession::objectChanged, this, &MainWindow::showObject);
  connect(session_, &GraspSession::volumeReady, this, [this] {
    const GraspQuality& q = session_->outcome().quality;
    handPanel_->setQuality(q.epsilon, q.volume, QString::fromStdString(q.reason));
  });
  statusBar()->showMessage("Open an object (File > Open) to begin");
  // Room for the session's view and its plan counterpart side by side, within the screen.
  const QRect screenRect = screen()->availableGeometry();
  resize(std::min(1600, screenRect.width()), std::min(1000, screenRect.height()));
  applyDefaultLayout();
  restoreSettings();
}

MainWindow::~MainWindow() {
  // The sessions (children) outlive our members: their jobs are cancelled and joined as they go.
  plans_->disconnect(this);
  doc_->disconnect(this);
  session_->disconnect(this);
}

void MainWindow::showOutcome() {
  const GraspSession& s = *session_;
  scene_->setHandState(s.state());
  scene_->setContacts(s.world() ? s.outcome().grasp.contacts : std::vector<Contact>{}, s.params().friction);
  scene_->setGraspShown(s.showsGrasp());
  if (s.closed()) statusBar()->showMessage(s.closedSummary());  // after Close (the panel's or --close)
  if (s.world()) tactile_->setReadings(s.outcome().tactile);
  handPanel_->setDofs(hand_->dofsOf(s.state()));
  handPanel_->setWrist(s.state().wrist);
  sphere3d_->setHandApproach(s.state().wrist.linear().col(2));  // the wrist's z is the approach axis
  const GraspQuality& q = s.outcome().quality;
  handPanel_->setQuality(q.epsilon, q.volume, QString::fromStdString(q.reason));
}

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
  if (session_->object()) t += " — " + QString::fromStdString(session_->object()->info.name);
  if (doc_->map()) t += " — " + (doc_->path().isEmpty() ? QString("new map") : QFileInfo(doc_->path()).fileName()) + (doc_->modified() ? " *" : "");
  setWindowTitle(t);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (doc_->modified()) {
    const QString name = doc_->path().isEmpty() ? QString("the new map") : QFileInfo(doc_->path()).fileName();
    const auto answer = QMessageBox::question(this, "Unsaved changes", "Save the changes to " + name + "?",
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save && doc_->path().isEmpty()) chooseSaveMapAs();
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && (doc_->path().isEmpty() || !doc_->save(&lastError_)))) {
      event->ignore();
      return;
    }
    // Discard keeps the autosave, so a regretted discard can still be recovered.
  }
  saveSettings();
  event->accept();
}

void MainWindow::setDatabasePath(const QString& path) {
  plans_->setDatabasePath(path);
  database_->setDatabase(path);
}

}  // namespace semgrasp::app
