// SPDX-License-Identifier: GPL-3.0-or-later
#include "views/mice_table_model.hpp"

#include <QBrush>
#include <QColor>
#include <QIcon>
#include <QPainter>
#include <QPixmap>
#include <QStringList>

#include "health_style.hpp"
#include "mouse_colors.hpp"
#include "tracking_session.hpp"

namespace odomice::ui {
namespace {

const QColor kGrey(150, 150, 150);

QIcon light(const QColor& color) {
  QPixmap pixmap(14, 14);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(color.darker(160), 1));
  painter.setBrush(color);
  painter.drawEllipse(QRectF(1.5, 1.5, 11, 11));
  return QIcon(pixmap);
}

}  // namespace

MiceTableModel::MiceTableModel(const TrackingSession* session, QObject* parent)
    : QAbstractTableModel(parent), session_(session) {
  reload();
  recheck_.setInterval(kRecheckMs);
  connect(&recheck_, &QTimer::timeout, this, [this] {
    if (rows_ > 0) emit dataChanged(index(0, 0), index(rows_ - 1, ColumnCount - 1));
  });
  recheck_.start();
}

// The states that are about the silence itself keep their word for it.
bool MiceTableModel::noData(std::size_t mouse) const {
  if (session_->feedState() != FeedState::running) return false;
  const MouseHealth h = session_->history().health(mouse);
  if (h == MouseHealth::silent || h == MouseHealth::removed || h == MouseHealth::saturated) return false;
  return session_->activity().no_data(mouse, std::int64_t(session_->clockS() * 1e6));
}

bool MiceTableModel::greyed(std::size_t mouse) const {
  return session_->feedState() != FeedState::running || noData(mouse);
}

int MiceTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : rows_; }
int MiceTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QString MiceTableModel::health_label(MouseHealth health) { return ui::health_label(health); }
QColor MiceTableModel::health_color(MouseHealth health) { return ui::health_color(health); }

QString MiceTableModel::tooltip(std::size_t mouse) const {
  const TrackHistory& history = session_->history();
  const MouseModel& model = history.mice()[mouse];
  const MouseHealth health = history.health(mouse);
  QStringList lines;
  const double shown_t = session_->streamTimeS() - session_->timeOriginS();
  switch (session_->feedState()) {
    case FeedState::paused: lines << tr("Paused: values at t = %1 s").arg(shown_t, 0, 'f', 1); break;
    case FeedState::ended: lines << tr("Replay ended: values at t = %1 s").arg(shown_t, 0, 'f', 1); break;
    case FeedState::connection_lost: lines << tr("Connection lost: values at t = %1 s").arg(shown_t, 0, 'f', 1); break;
    case FeedState::closed: break;
    case FeedState::running:
      if (noData(mouse))
        lines << tr("No data: no report for %1 s (a still mouse sends nothing); last state below")
                     .arg(session_->activity().silent_for_s(mouse, std::int64_t(session_->clockS() * 1e6)), 0, 'f', 1);
      break;
  }
  if (session_->activity().moving_alone(mouse)) lines << tr("Only this mouse is moving");
  // Which device: the calibration's record of it (what was matched).
  lines << tr("%1 — port %2, node %3")
               .arg(model.device.name.empty() ? tr("mouse %1").arg(mouse + 1) : QString::fromStdString(model.device.name),
                    model.device.port.empty() ? tr("(none)") : QString::fromStdString(model.device.port),
                    model.device.node.empty() ? tr("(none)") : QString::fromStdString(model.device.node));
  lines << tr("%1: %2").arg(health_label(health), health_reason(health));
  const double speed = history.last_sensor_speed_mps(mouse), limit = model.max_speed_mps;
  lines << tr("sensor speed %1 m/s of its %2 m/s limit (%3 %)")
               .arg(speed, 0, 'f', 2)
               .arg(limit, 0, 'f', 2)
               .arg(limit > 0 ? 100.0 * speed / limit : 0.0, 0, 'f', 0);
  lines << tr("residual %1 mm (outlier threshold %2 mm)")
               .arg(history.last_residual_m(mouse) * 1e3, 0, 'f', 3)
               .arg(history.last_threshold_m() * 1e3, 0, 'f', 3);
  return lines.join(QLatin1Char('\n'));
}

QVariant MiceTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rows_) return {};
  const auto mouse = std::size_t(index.row());
  const TrackHistory& history = session_->history();
  const MouseModel& model = history.mice()[mouse];
  const MouseHealth health = history.health(mouse);
  const bool alone = session_->activity().moving_alone(mouse);
  const bool no_data = noData(mouse), grey = greyed(mouse);
  switch (role) {
    case Qt::DisplayRole:
      switch (index.column()) {
        case Name:
          return model.device.name.empty() ? tr("mouse %1").arg(index.row() + 1)
                                           : QString::fromStdString(model.device.name);
        case Port: return QString::fromStdString(model.device.port);
        case Status: return no_data ? tr("no data") : health_label(health);
        case Rate: return QStringLiteral("%1 Hz").arg(grey ? 0.0 : session_->activity().rate_hz(mouse), 0, 'f', 0);
        case Residual:
          return QStringLiteral("%1 mm").arg(history.last_residual_m(mouse) * 1e3, 0, 'f', 3);
      }
      break;
    case Qt::DecorationRole:
      if (index.column() == Status) return light(grey ? kGrey : health_color(health));
      if (index.column() == Name) return light(mouse_color(mouse));
      break;
    case Qt::BackgroundRole:
      if (alone && !grey) return QBrush(QColor(255, 240, 150));
      break;
    case Qt::ForegroundRole:
      if (grey) return QBrush(kGrey);
      break;
    case Qt::ToolTipRole: return tooltip(mouse);
    case Qt::TextAlignmentRole:
      if (index.column() == Rate || index.column() == Residual)
        return int(Qt::AlignRight | Qt::AlignVCenter);
      break;
    case HealthRole: return int(health);
    case MovingAloneRole: return alone;
    case NoDataRole: return grey;
  }
  return {};
}

QVariant MiceTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case Name: return tr("Mouse");
    case Port: return tr("Port");
    case Status: return tr("Status");
    case Rate: return tr("Report rate");
    case Residual: return tr("Residual");
  }
  return {};
}

void MiceTableModel::reload() {
  beginResetModel();
  rows_ = int(session_->history().mouse_count());
  endResetModel();
}

void MiceTableModel::refresh() {
  if (rows_ != int(session_->history().mouse_count())) return reload();
  if (rows_ > 0) emit dataChanged(index(0, 0), index(rows_ - 1, ColumnCount - 1));
}

}  // namespace odomice::ui
