// The view beside the session's (the paper's Fig. 14): a planned grasp on the target next to the
// exemplar it came from on the source. It always shows the counterpart of the session object, so
// both pictures are there whichever one the person is working on; what that is, is decided by
// counterpartOf (app/session/plan_counterpart.h), and drawn here.
#include <QLabel>
#include <QSplitter>

#include "app/gui/main_window.h"
#include "app/session/plan_counterpart.h"
#include "widgets/scene_view.h"

namespace semgrasp::app {

QString MainWindow::compareCaption() const {
  return compare_->parentWidget()->isHidden() ? QString() : compareLabel_->text();
}

void MainWindow::updateCompare() {
  QWidget* box = compare_->parentWidget();
  const Counterpart c = counterpartOf(*session_, *doc_, *plans_, compareAction_->isChecked());
  mainLabel_->setText(c.sessionCaption);
  if (!c.error.isEmpty()) lastError_ = c.error;
  if (!c.object) {
    box->hide();
    compareObject_.clear();
    return;
  }
  const std::string key = c.object->info.name + "@" + c.object->contentHash();
  if (compareObject_ != key) {
    compare_->setObject(*c.object);
    compareObject_ = key;
  }
  compare_->setHandVisible(c.hand.has_value());
  if (c.hand) compare_->setHandState(*c.hand);
  compare_->setContacts(c.contacts, session_->params().friction);
  compareLabel_->setText(c.caption);
  views_->insertWidget(c.onLeft ? 0 : 1, box);
  if (box->isHidden()) {
    box->show();
    // Side by side, each half of the 3-D area: neither picture is a sliver.
    const int half = views_->width() / 2;
    views_->setSizes({half, half});
  }
  if (c.hand) compare_->fitView();
}

}  // namespace semgrasp::app
