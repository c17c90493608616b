// SPDX-License-Identifier: GPL-3.0-or-later
// MiceTableModel: one row per calibrated mouse — name, port, status light
// (the estimator's health: ok / outlier / lifted / too fast / noisy /
// dropped events / unplugged, colours of health_style.hpp), report rate and
// current residual. Every cell's tooltip names the device (name, port,
// node) and says why the mouse is in its state (explain()) with the
// numbers: its sensor speed against its limit, its residual against the
// threshold. The row of a mouse moving alone is highlighted, so a user can
// rub one mouse and see which row it is.
//
// Nothing stale looks current: a mouse without a report for more than
// MouseActivity::kNoDataAfterS while the source runs shows "no data" (grey,
// 0 Hz) instead of its last state; while the source is paused, ended or
// disconnected every row is greyed, 0 Hz, its tooltip saying why (the
// FeedLine above the table says it in words). A timer re-reads the rows:
// a silent source sends no update.
#pragma once

#include <QAbstractTableModel>
#include <QTimer>

#include <vector>

#include "odomice/estimator.hpp"

namespace odomice::ui {

class TrackingSession;

class MiceTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Name, Port, Status, Rate, Residual, ColumnCount };
  static constexpr int HealthRole = Qt::UserRole + 1;     // MouseHealth as int
  static constexpr int MovingAloneRole = Qt::UserRole + 2;  // bool
  static constexpr int NoDataRole = Qt::UserRole + 3;       // bool: no report lately, or the source stopped
  static constexpr int kRecheckMs = 250;

  explicit MiceTableModel(const TrackingSession* session, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  // Re-reads the session: rows when the source changed, values otherwise.
  void reload();
  void refresh();

  // health_style.hpp's, kept here for the tests and views that used them.
  static QString health_label(MouseHealth health);
  static QColor health_color(MouseHealth health);
  QString tooltip(std::size_t mouse) const;  // the row's tooltip

 private:
  bool noData(std::size_t mouse) const;  // its own silence while the source runs
  bool greyed(std::size_t mouse) const;  // noData(), or the source does not run

  const TrackingSession* session_;
  int rows_ = 0;
  QTimer recheck_;
};

}  // namespace odomice::ui
