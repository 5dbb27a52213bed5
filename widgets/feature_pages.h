#pragma once
// Pages of feature charts in one window, one page at a time, with a pager above them: step 2's
// views of the live estimate (the planning panel's "Step 2…"), each the target's view and feature
// beside the map entry that view was matched to. The charts are a FeatureCharts, at its own size.
#include <QString>
#include <QWidget>
#include <vector>

#include "widgets/feature_charts.h"

class QLabel;
class QPushButton;

namespace semgrasp::widgets {

class FeaturePages : public QWidget {
  Q_OBJECT

 public:
  struct Page {
    QString name = {};                              // the pager's words for it, after "View i of n: "
    std::vector<FeatureCharts::Panel> panels = {};
    QString caption = {};
  };

  explicit FeaturePages(QWidget* parent = nullptr);

  // The pages, shown from the first.
  void setPages(std::vector<Page> pages);
  int pageCount() const { return static_cast<int>(pages_.size()); }
  int page() const { return page_; }
  void setPage(int page);  // clamped to the pages there are
  FeatureCharts* charts() const { return charts_; }
  QPushButton* previousButton() const { return previous_; }
  QPushButton* nextButton() const { return next_; }
  QString pagerText() const;  // "View 3 of 12: …", as the label above the charts says

 signals:
  void pageChanged(int page);

 private:
  void showPage();

  std::vector<Page> pages_;
  int page_ = 0;
  QPushButton* previous_ = nullptr;
  QPushButton* next_ = nullptr;
  QLabel* label_ = nullptr;
  FeatureCharts* charts_ = nullptr;
};

}  // namespace semgrasp::widgets
