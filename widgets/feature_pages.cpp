#include "widgets/feature_pages.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

namespace semgrasp::widgets {

FeaturePages::FeaturePages(QWidget* parent) : QWidget(parent) {
  setObjectName("featurePages");
  previous_ = new QPushButton("◀ Previous view", this);
  previous_->setObjectName("previousPage");
  previous_->setShortcut(QKeySequence(Qt::Key_Left));
  next_ = new QPushButton("Next view ▶", this);
  next_->setObjectName("nextPage");
  next_->setShortcut(QKeySequence(Qt::Key_Right));
  label_ = new QLabel(this);
  label_->setObjectName("pageLabel");
  charts_ = new FeatureCharts(this);
  auto* pager = new QHBoxLayout;
  pager->addWidget(previous_);
  pager->addWidget(label_, 1);
  pager->addWidget(next_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(pager);
  layout->addWidget(charts_, 1);
  connect(previous_, &QPushButton::clicked, this, [this] { setPage(page_ - 1); });
  connect(next_, &QPushButton::clicked, this, [this] { setPage(page_ + 1); });
}

void FeaturePages::setPages(std::vector<Page> pages) {
  pages_ = std::move(pages);
  page_ = 0;
  showPage();
}

void FeaturePages::setPage(int page) {
  const int clamped = std::clamp(page, 0, std::max(0, pageCount() - 1));
  if (clamped == page_) return;
  page_ = clamped;
  showPage();
  emit pageChanged(page_);
}

QString FeaturePages::pagerText() const {
  if (pages_.empty()) return {};
  return QString("View %1 of %2: %3").arg(page_ + 1).arg(pageCount()).arg(pages_[static_cast<size_t>(page_)].name);
}

void FeaturePages::showPage() {
  previous_->setEnabled(page_ > 0);
  next_->setEnabled(page_ + 1 < pageCount());
  label_->setText(pagerText());
  if (pages_.empty()) charts_->setPanels({}, {});
  else charts_->setPanels(pages_[static_cast<size_t>(page_)].panels, pages_[static_cast<size_t>(page_)].caption);
}

}  // namespace semgrasp::widgets
