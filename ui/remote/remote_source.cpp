// SPDX-License-Identifier: GPL-3.0-or-later
#include "remote/remote_source.hpp"

#include <QThread>
#include <QTimer>
#include <QWebSocket>
#include <QWebSocketHandshakeOptions>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>

#include "odomice/foxglove_decode.hpp"
#include "odomice/foxglove_json.hpp"
#include "odomice/foxglove_protocol.hpp"
#include "odomice/stream_clock.hpp"

namespace odomice::ui {
namespace {

constexpr int kFirstRetryMs = 250;
constexpr int kMaxRetryMs = 4000;
constexpr auto kReadWait = std::chrono::milliseconds(50);
// The queue between the client and read(): a minute of 4 mice at 1 kHz; a
// reader that stalls longer than that loses the oldest frames (counted).
constexpr std::size_t kMaxQueuedFrames = 240000;

// Frames are re-timed onto this machine's CLOCK_MONOTONIC, kMarginUs ahead:
// the GUI's live loop advances the estimator on it while no frame comes, and
// a frame stamped before "now" could land in a step already closed.
constexpr std::int64_t kMarginUs = 100'000;
// Mid-stream the offset is only raised at a pause of the robot's stream (no
// frame of any mouse for this long), where it inserts still time where the
// robot stood still anyway: a frame's counts are spread back over at most
// 1.5 report periods (<= 12.75 ms), so no mouse's interval straddles such a
// pause either. Raised in motion (a batch held > kMarginUs by the network),
// it shifted every later frame by the delay: a false stop of that length in
// the steps (tst_remote_source: 250 ms held, 25 still steps inserted, the
// speed plot dropping to 0) and the last poll before the cut split between
// steps for one mouse and not the others.
constexpr std::int64_t kRetimePauseUs = 50'000;

QString qstring(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }
std::string_view view(const QByteArray& b) { return {b.constData(), std::size_t(b.size())}; }

// A device's identity across messages and reconnections: its USB port, else
// node and name (simulated or file devices may have no port).
std::string device_key(const DeviceInfo& d) {
  return d.port.empty() ? d.node + "|" + d.name : "port:" + d.port;
}

}  // namespace

namespace {
std::mutex g_latest_mutex;
RemoteSource::Impl* g_latest = nullptr;  // guarded by g_latest_mutex
}  // namespace

struct RemoteSource::Impl {
  std::string address;
  QUrl url;

  mutable std::mutex mutex;
  std::condition_variable cv;
  std::deque<Frame> queue;
  std::vector<DeviceInfo> devices;
  bool have_devices = false;
  RemoteStatus status;

  QThread thread;
  QObject* client = nullptr;  // lives on `thread`

  ~Impl() {
    {
      std::lock_guard lock(g_latest_mutex);
      if (g_latest == this) g_latest = nullptr;
    }
    if (client) {
      QObject* c = client;
      QMetaObject::invokeMethod(c, [c] { delete c; }, Qt::BlockingQueuedConnection);
    }
    thread.quit();
    thread.wait();
  }
};

namespace {

// The WebSocket side, on the client thread.
class Client : public QObject {
 public:
  explicit Client(RemoteSource::Impl* shared) : shared_(shared) {}
  ~Client() override {
    stopping_ = true;
    if (socket_) socket_->abort();
  }

  void start() {
    socket_ = new QWebSocket(QString(), QWebSocketProtocol::VersionLatest, this);
    retry_ = new QTimer(this);
    retry_->setSingleShot(true);
    connect(retry_, &QTimer::timeout, this, [this] { open(); });
    connect(socket_, &QWebSocket::connected, this, [this] { onConnected(); });
    connect(socket_, &QWebSocket::disconnected, this, [this] { onLost(socket_->closeReason()); });
    // Qt 6.4 names the signal error() (errorOccurred() came in 6.5).
    connect(socket_, qOverload<QAbstractSocket::SocketError>(&QWebSocket::error), this,
            [this](QAbstractSocket::SocketError) { onLost(socket_->errorString()); });
    connect(socket_, &QWebSocket::textMessageReceived, this, [this](const QString& m) { onText(m); });
    connect(socket_, &QWebSocket::binaryMessageReceived, this,
            [this](const QByteArray& m) { onBinary(m); });
    open();
  }

 private:
  void open() {
    QWebSocketHandshakeOptions options;
    options.setSubprotocols({qstring(foxglove::kSubprotocol)});
    setState(false, "connecting to " + shared_->address + "…");
    socket_->open(shared_->url, options);
  }

  void setState(bool connected, std::string state) {
    std::lock_guard lock(shared_->mutex);
    shared_->status.connected = connected;
    shared_->status.state = std::move(state);
  }

  void onConnected() {
    setState(true, "connected to " + shared_->address);
  }

  void onLost(const QString& why) {
    if (stopping_ || ended_ || retry_->isActive() || in_lost_) return;
    if (socket_->closeCode() == QWebSocketProtocol::CloseCodeGoingAway &&
        socket_->closeReason() == qstring(foxglove::kReplayFinishedReason)) {
      // The served recording ended: its last frames are in the queue; read()
      // hands them over, then at_end() says so (the estimator finishes).
      ended_ = true;
      std::lock_guard lock(shared_->mutex);
      shared_->status.connected = false;
      shared_->status.ended = true;
      shared_->status.state = "replay finished (" + shared_->address + ")";
      shared_->cv.notify_all();
      return;
    }
    in_lost_ = true;  // abort() below emits disconnected() at once
    if (socket_->state() != QAbstractSocket::UnconnectedState) socket_->abort();
    in_lost_ = false;
    {
      std::lock_guard lock(shared_->mutex);
      if (streaming_) ++shared_->status.gaps;
    }
    streaming_ = false;
    after_reconnect_ = true;
    const std::string reason = why.isEmpty() ? std::string("connection lost") : why.toStdString();
    setState(false, shared_->address + ": " + reason + "; reconnecting in " +
                        QString::number(retry_ms_ / 1000.0, 'g', 2).toStdString() + " s");
    retry_->start(retry_ms_);
    retry_ms_ = std::min(retry_ms_ * 2, kMaxRetryMs);
  }

  void onText(const QString& text) {
    const QByteArray utf8 = text.toUtf8();
    const auto channel = foxglove::advertised_channel_id(view(utf8), foxglove::kFramesTopic);
    if (!channel) return;
    socket_->sendTextMessage(qstring(foxglove::subscribe_message(kSubscriptionId, *channel)));
  }

  void onBinary(const QByteArray& data) {
    const auto message = foxglove::decode_message_data(view(data));
    if (!message || message->subscription_id != kSubscriptionId) return;
    auto batch = foxglove::decode_raw_frames(message->payload);
    if (!batch) {
      // Nothing of a malformed message is used (its frames are not counted:
      // it does not say how many it had).
      std::lock_guard lock(shared_->mutex);
      ++shared_->status.bad_messages;
      shared_->status.last_bad_message = batch.error().message;
      return;
    }

    // The message's device list → our device indices.
    std::vector<int> local;
    std::lock_guard lock(shared_->mutex);
    if (!shared_->have_devices) {
      shared_->devices = batch->devices;
      for (std::size_t i = 0; i < batch->devices.size(); ++i) index_of_[device_key(batch->devices[i])] = int(i);
      shared_->have_devices = true;
    }
    for (const auto& info : batch->devices) {
      const auto it = index_of_.find(device_key(info));
      local.push_back(it == index_of_.end() ? -1 : it->second);
    }

    bool delivered = false;
    for (const Frame& f : batch->frames) {
      if (local[f.device] < 0) {
        ++shared_->status.dropped_frames;
        continue;
      }
      const std::int64_t remote_us = f.t_us;
      std::int64_t t_us = remote_us + offset_us_;
      // The offset stays constant (the robot's time steps are kept). It only
      // grows, for the first frame, after a reconnection when a frame would
      // fall behind the local clock or the last frame (a restarted server
      // whose clock starts over), and mid-stream for a frame behind the
      // local clock (a network that got slower) only at a pause of the
      // robot's stream (kRetimePauseUs). A late frame in motion keeps its
      // place: the estimator has not closed its step unless the window
      // waited past the margin for it (then its counts go to the next step).
      const std::int64_t now_us = monotonic_now_us();
      const bool at_pause = last_remote_us_ >= 0 && remote_us - last_remote_us_ >= kRetimePauseUs;
      if (last_t_us_ < 0 || (after_reconnect_ && (t_us < now_us || t_us <= last_t_us_)) ||
          (t_us < now_us && at_pause)) {
        offset_us_ = std::max(now_us + kMarginUs - remote_us,
                              last_t_us_ < 0 ? INT64_MIN / 2 : last_t_us_ + 1000 - remote_us);
        t_us = remote_us + offset_us_;
      }
      after_reconnect_ = false;
      last_t_us_ = std::max(last_t_us_, t_us);
      last_remote_us_ = remote_us;
      const Frame frame{t_us, DeviceIndex(local[f.device]), f.kind, f.dx, f.dy};
      if (shared_->queue.size() >= kMaxQueuedFrames) {
        shared_->queue.pop_front();
        ++shared_->status.dropped_frames;
      }
      shared_->queue.push_back(frame);
      ++shared_->status.frames;
      delivered = true;
    }
    if (delivered && !streaming_) {
      streaming_ = true;
      retry_ms_ = kFirstRetryMs;  // a working connection resets the backoff
      shared_->status.state = "streaming from " + shared_->address;
    }
    shared_->cv.notify_all();
  }

  static constexpr int kSubscriptionId = 1;
  RemoteSource::Impl* shared_;
  QWebSocket* socket_ = nullptr;
  QTimer* retry_ = nullptr;
  int retry_ms_ = kFirstRetryMs;
  bool streaming_ = false;
  bool after_reconnect_ = false;
  bool stopping_ = false;
  bool in_lost_ = false;
  bool ended_ = false;
  std::int64_t last_t_us_ = -1, offset_us_ = 0;
  std::int64_t last_remote_us_ = -1;  // the robot's stamp of the last frame delivered
  std::map<std::string, int> index_of_;
};

}  // namespace

RemoteSource::RemoteSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RemoteSource::~RemoteSource() = default;

Result<std::unique_ptr<RemoteSource>> RemoteSource::connect(const std::string& address,
                                                            std::chrono::milliseconds first_frames) {
  auto impl = std::make_unique<Impl>();
  impl->address = address;
  const QString text = QString::fromStdString(address);
  impl->url = QUrl(text.startsWith(QLatin1String("ws://")) ? text : QStringLiteral("ws://") + text + QLatin1Char('/'));
  if (!impl->url.isValid() || impl->url.host().isEmpty() || impl->url.port() <= 0)
    return Error{Errc::invalid_argument, address + ": expected HOST:PORT, e.g. " + kDefaultRobotAddress};
  impl->thread.setObjectName(QStringLiteral("odomice remote"));
  impl->thread.start();
  auto* client = new Client(impl.get());
  client->moveToThread(&impl->thread);
  impl->client = client;
  QMetaObject::invokeMethod(client, [client] { client->start(); }, Qt::QueuedConnection);

  std::unique_lock lock(impl->mutex);
  if (!impl->cv.wait_for(lock, first_frames, [&] { return impl->have_devices; })) {
    const std::string state = impl->status.state;
    lock.unlock();
    return Error{Errc::io_error, address + ": no odomice frames within " +
                                     std::to_string(first_frames.count() / 1000.0).substr(0, 3) +
                                     " s (" + state + "); is `odomice serve` running and are the mice moving?"};
  }
  lock.unlock();
  {
    std::lock_guard latest(g_latest_mutex);
    g_latest = impl.get();
  }
  return std::unique_ptr<RemoteSource>(new RemoteSource(std::move(impl)));
}

std::vector<DeviceInfo> RemoteSource::devices() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->devices;
}

Result<std::size_t> RemoteSource::read(std::span<Frame> out) {
  std::unique_lock lock(impl_->mutex);
  impl_->cv.wait_for(lock, kReadWait, [&] { return !impl_->queue.empty(); });
  const std::size_t n = std::min(out.size(), impl_->queue.size());
  std::copy_n(impl_->queue.begin(), n, out.begin());
  impl_->queue.erase(impl_->queue.begin(), impl_->queue.begin() + std::ptrdiff_t(n));
  return n;
}

bool RemoteSource::at_end() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->status.ended && impl_->queue.empty();
}

std::int64_t RemoteSource::delivery_latency_us() const { return kMarginUs; }

std::string RemoteSource::description() const { return "robot " + impl_->address; }

std::optional<RemoteStatus> RemoteSource::latest_status() {
  std::lock_guard latest(g_latest_mutex);
  if (!g_latest) return std::nullopt;
  std::lock_guard lock(g_latest->mutex);
  return g_latest->status;
}

RemoteStatus RemoteSource::status() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->status;
}

}  // namespace odomice::ui
