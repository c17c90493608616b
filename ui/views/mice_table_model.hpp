// MiceTableModel: one row per calibrated mouse — name, port, status light
// (ok / outlier / silent / dropped / unplugged from the estimator's health),
// report rate and current residual. The row of a mouse moving alone is
// highlighted, so a user can rub one mouse and see which row it is.
#pragma once

#include <QAbstractTableModel>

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

  explicit MiceTableModel(const TrackingSession* session, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  // Re-reads the session: rows when the source changed, values otherwise.
  void reload();
  void refresh();

  static QString health_label(MouseHealth health);
  static QColor health_color(MouseHealth health);

 private:
  const TrackingSession* session_;
  int rows_ = 0;
};

}  // namespace odomice::ui
