// SPDX-License-Identifier: MIT
// Device tests of LiveSource: the real libevdev reader thread against umockdev
// fake mice (runs under umockdev-wrapper). Motion is injected as raw
// input_events into each fake node; the truth is what we wrote.
#include <QTest>

#include <algorithm>
#include <limits>

#include <fcntl.h>
#include <grp.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <random>

#include "fake_testbed.hpp"
#include "odomice/live_source.hpp"
#include "odomice/log.hpp"

using namespace odomice;
using namespace odomice::test;

namespace {

// Collects log messages (the handler may be called from the reader thread).
struct LogCapture {
  std::mutex mutex;
  std::vector<std::pair<LogLevel, std::string>> messages;
  LogCapture() {
    set_log_handler([this](LogLevel level, std::string_view m) {
      std::lock_guard lock(mutex);
      messages.emplace_back(level, std::string(m));
      if (std::getenv("ODOMICE_TEST_LOG")) std::fprintf(stderr, "log: %.*s\n", int(m.size()), m.data());
    });
  }
  ~LogCapture() { set_log_handler({}); }
  bool contains(LogLevel level, const std::string& text) {
    std::lock_guard lock(mutex);
    for (const auto& [l, m] : messages)
      if (l == level && m.find(text) != std::string::npos) return true;
    return false;
  }
};

// Reads frames until `done(all frames so far)` or `timeout_ms`.
std::vector<Frame> read_until(LiveSource& source, const std::function<bool(const std::vector<Frame>&)>& done,
                              int timeout_ms = 3000) {
  std::vector<Frame> all;
  std::vector<Frame> buf(512);
  const auto deadline = monotonic_now_us() + std::int64_t{timeout_ms} * 1000;
  while (!done(all) && monotonic_now_us() < deadline) {
    auto n = source.read(buf);
    if (!n) break;
    all.insert(all.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(*n));
  }
  return all;
}

std::size_t count(const std::vector<Frame>& frames, FrameKind kind, int device = -1) {
  std::size_t n = 0;
  for (const auto& f : frames)
    if (f.kind == kind && (device < 0 || f.device == device)) ++n;
  return n;
}

struct Sums {
  std::int64_t x = 0, y = 0, frames = 0;
};
std::map<int, Sums> motion_sums(const std::vector<Frame>& frames) {
  std::map<int, Sums> s;
  for (const auto& f : frames)
    if (f.kind == FrameKind::motion) {
      s[f.device].x += f.dx;
      s[f.device].y += f.dy;
      ++s[f.device].frames;
    }
  return s;
}

bool non_decreasing(const std::vector<Frame>& frames) {
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (frames[i].t_us < frames[i - 1].t_us) return false;
  return true;
}

}  // namespace

class TestLiveSource : public QObject {
  Q_OBJECT
 private slots:
  void recorded_sums_equal_the_injected_ones() {
    LogCapture logs;
    FakeTestbed bed;
    const std::vector<FakeDevice> mice{mouse_on_port(10, 1), mouse_on_port(11, 2), mouse_on_port(12, 3)};
    for (const auto& m : mice) QVERIFY2(bed.add(m), bed.error().c_str());
    auto source = LiveSource::open({mice[0].node(), mice[1].node(), mice[2].node()});
    QVERIFY2(source.ok(), source.ok() ? "" : source.error().message.c_str());
    QCOMPARE((*source)->devices().size(), std::size_t{3});
    QCOMPARE((*source)->devices()[1].port, std::string("usb-0000:00:14.0-2"));
    QCOMPARE((*source)->devices()[1].name, std::string("Fake Mouse on port 2"));

    // 300 reports per mouse, 1 ms apart, the three mice 1/3 ms out of phase,
    // with random counts including single-axis reports.
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> counts(-40, 40);
    std::map<int, std::vector<Frame>> injected;  // per mouse, in order
    std::vector<Frame> frames;
    const std::int64_t t0 = monotonic_now_us();
    for (int k = 0; k < 300; ++k) {
      for (int i = 0; i < 3; ++i) {
        int dx = counts(rng), dy = counts(rng);
        if (k % 17 == 0) dy = 0;
        if (dx == 0 && dy == 0) dx = 1;
        const std::int64_t t = t0 + k * 1000 + i * 333;
        QVERIFY(bed.write_motion(mice[i], t, dx, dy));
        injected[i].push_back(Frame{t, static_cast<DeviceIndex>(i), FrameKind::motion, dx, dy});
      }
      if (k % 20 == 19) {  // let the reader catch up (see fake_testbed.hpp)
        const std::size_t want = static_cast<std::size_t>(3 * (k + 1));
        const auto more = read_until(**source, [&](const auto& f) { return count(f, FrameKind::motion) + frames.size() >= want; });
        frames.insert(frames.end(), more.begin(), more.end());
        QCOMPARE(frames.size(), want);
      }
    }
    QCOMPARE(frames.size(), std::size_t{900});  // no markers in a clean run
    // Frame by frame, per mouse: the counts and the kernel timestamp exactly
    // as injected (nothing lost, merged, split or re-stamped), in time order
    // per mouse. Across mice a frame may come after a later one of another
    // mouse (injected in bursts, they reach the reader out of stamp order);
    // such frames are counted, not re-stamped.
    std::uint64_t late = 0;
    std::int64_t latest = std::numeric_limits<std::int64_t>::min();
    for (const auto& f : frames) {
      if (f.t_us < latest) ++late;
      latest = std::max(latest, f.t_us);
    }
    for (int i = 0; i < 3; ++i) {
      std::vector<Frame> got;
      for (const auto& f : frames)
        if (f.device == i) got.push_back(f);
      QVERIFY(non_decreasing(got));
      QCOMPARE(got.size(), injected[i].size());
      for (std::size_t j = 0; j < got.size(); ++j) {
        QCOMPARE(got[j].dx, injected[i][j].dx);
        QCOMPARE(got[j].dy, injected[i][j].dy);
        QCOMPARE(got[j].t_us, injected[i][j].t_us);
      }
      QCOMPARE((*source)->state(static_cast<DeviceIndex>(i)).frames, std::uint64_t(injected[i].size()));
    }
    QCOMPARE((*source)->late_frames(), late);
    QCOMPARE((*source)->overflowed_frames(), std::uint64_t{0});

    // umockdev refuses EVIOCSCLOCKID: we carry on, say so, and know it.
    QVERIFY(!(*source)->state(0).clock_monotonic);
    QVERIFY(logs.contains(LogLevel::warning, "refused CLOCK_MONOTONIC"));
  }

  void one_mouse_keeps_its_kernel_timestamps() {
    FakeTestbed bed;
    const FakeDevice m = mouse_on_port(10, 1);
    QVERIFY2(bed.add(m), bed.error().c_str());
    auto source = LiveSource::open({m.node()});
    QVERIFY(source.ok());
    const std::int64_t t0 = 1'000'000'000;  // any clock: passed through as is
    for (int k = 0; k < 40; ++k) QVERIFY(bed.write_motion(m, t0 + k * 8000 + (k % 3), k + 1, -k));
    const auto frames = read_until(**source, [](const auto& f) { return count(f, FrameKind::motion) >= 40; });
    QCOMPARE(frames.size(), std::size_t{40});
    for (int k = 0; k < 40; ++k) {
      QCOMPARE(frames[k].t_us, t0 + k * 8000 + (k % 3));
      QCOMPARE(frames[k].dx, k + 1);
      QCOMPARE(frames[k].dy, -k);
    }
    QCOMPARE((*source)->late_frames(), std::uint64_t{0});
  }

  void all_mice_when_no_node_is_given() {
    FakeTestbed bed;
    FakeDevice kbd = mouse_on_port(13, 9);
    kbd.kind = FakeKind::keyboard;
    for (const auto& d : {mouse_on_port(10, 1), mouse_on_port(11, 2), kbd}) QVERIFY2(bed.add(d), bed.error().c_str());
    auto source = LiveSource::open({});
    QVERIFY2(source.ok(), source.ok() ? "" : source.error().message.c_str());
    QCOMPARE((*source)->devices().size(), std::size_t{2});
    QCOMPARE((*source)->devices()[0].node, std::string("/dev/input/event10"));
    QCOMPARE((*source)->devices()[1].node, std::string("/dev/input/event11"));
  }

  void no_mice_is_a_clear_error() {
    FakeTestbed bed;
    auto source = LiveSource::open({});
    QVERIFY(!source.ok());
    QCOMPARE(source.error().code, Errc::not_found);
    QVERIFY2(source.error().message.find("no mice found") != std::string::npos, source.error().message.c_str());
  }

  void keyboard_node_is_not_a_mouse() {
    FakeTestbed bed;
    FakeDevice kbd = mouse_on_port(13, 9);
    kbd.kind = FakeKind::keyboard;
    QVERIFY2(bed.add(kbd), bed.error().c_str());
    auto source = LiveSource::open({kbd.node()});
    QVERIFY(!source.ok());
    QCOMPARE(source.error().code, Errc::invalid_argument);
    QVERIFY2(source.error().message.find("not a mouse") != std::string::npos, source.error().message.c_str());
  }

  void syn_dropped_gives_a_marker_and_a_count() {
    FakeTestbed bed;
    const FakeDevice m = mouse_on_port(10, 1);
    QVERIFY2(bed.add(m), bed.error().c_str());
    auto source = LiveSource::open({m.node()});
    QVERIFY(source.ok());
    const std::int64_t t0 = monotonic_now_us();
    for (int k = 0; k < 5; ++k) QVERIFY(bed.write_motion(m, t0 + k * 1000, 10, -3));
    QVERIFY(bed.write_dropped(m, t0 + 5000));
    // libevdev drops whatever is queued after SYN_DROPPED (stale state), so
    // the motion after the gap is written once the marker is through.
    auto frames = read_until(**source, [](const auto& f) { return count(f, FrameKind::dropped) >= 1; });
    QCOMPARE(count(frames, FrameKind::dropped), std::size_t{1});
    QCOMPARE(count(frames, FrameKind::motion), std::size_t{5});
    QCOMPARE(frames.back().kind, FrameKind::dropped);
    QCOMPARE(frames.back().t_us, t0 + 5000);  // the SYN_DROPPED's own time
    QCOMPARE((*source)->state(0).dropped, std::uint64_t{1});

    for (int k = 0; k < 4; ++k) QVERIFY(bed.write_motion(m, t0 + 10000 + k * 1000, -2, 7));
    const auto after = read_until(**source, [](const auto& f) { return count(f, FrameKind::motion) >= 4; });
    const auto sums = motion_sums(after);
    QCOMPARE(sums.at(0).x, std::int64_t{-8});
    QCOMPARE(sums.at(0).y, std::int64_t{28});
    QCOMPARE((*source)->state(0).dropped, std::uint64_t{1});
    QCOMPARE((*source)->state(0).frames, std::uint64_t{9});
  }

  void unplugging_one_of_three_keeps_the_others_and_replug_rebinds() {
    LogCapture logs;
    FakeTestbed bed;
    const std::vector<FakeDevice> mice{mouse_on_port(10, 1), mouse_on_port(11, 2), mouse_on_port(12, 3)};
    for (const auto& m : mice) QVERIFY2(bed.add(m), bed.error().c_str());
    auto source = LiveSource::open({mice[0].node(), mice[1].node(), mice[2].node()});
    QVERIFY(source.ok());
    LiveSource& s = **source;

    std::int64_t t = monotonic_now_us();
    for (int k = 0; k < 10; ++k)
      for (int i = 0; i < 3; ++i) QVERIFY(bed.write_motion(mice[i], t + k * 1000 + i * 100, 1, 2));
    auto frames = read_until(s, [](const auto& f) { return count(f, FrameKind::motion) >= 30; });
    QCOMPARE(count(frames, FrameKind::motion), std::size_t{30});

    bed.remove(mice[1]);
    frames = read_until(s, [](const auto& f) { return count(f, FrameKind::device_removed) >= 1; });
    QCOMPARE(count(frames, FrameKind::device_removed), std::size_t{1});
    QCOMPARE(count(frames, FrameKind::device_removed, 1), std::size_t{1});
    QVERIFY(!s.state(1).present);
    QCOMPARE(s.state(1).removals, std::uint64_t{1});
    QVERIFY(s.state(0).present && s.state(2).present);

    // The two others keep tracking.
    t = monotonic_now_us();
    for (int k = 0; k < 20; ++k) {
      QVERIFY(bed.write_motion(mice[0], t + k * 1000, 3, 0));
      QVERIFY(bed.write_motion(mice[2], t + k * 1000 + 500, 0, -5));
    }
    frames = read_until(s, [](const auto& f) { return count(f, FrameKind::motion) >= 40; });
    auto sums = motion_sums(frames);
    QCOMPARE(sums.size(), std::size_t{2});
    QCOMPARE(sums.at(0).x, std::int64_t{60});
    QCOMPARE(sums.at(2).y, std::int64_t{-100});

    // Replugged on the same port, under a new node name: same DeviceIndex.
    FakeDevice again = mouse_on_port(14, 2);
    QVERIFY2(bed.add(again), bed.error().c_str());
    frames = read_until(s, [](const auto& f) { return count(f, FrameKind::device_added) >= 1; });
    QCOMPARE(count(frames, FrameKind::device_added, 1), std::size_t{1});
    QVERIFY(s.state(1).present);
    QCOMPARE(s.state(1).rebinds, std::uint64_t{1});
    QCOMPARE(s.devices().size(), std::size_t{3});
    QCOMPARE(s.devices()[1].node, std::string("/dev/input/event14"));
    QCOMPARE(s.devices()[1].port, std::string("usb-0000:00:14.0-2"));

    t = monotonic_now_us();
    for (int k = 0; k < 5; ++k) QVERIFY(bed.write_motion(again, t + k * 1000, -4, 4));
    frames = read_until(s, [](const auto& f) { return count(f, FrameKind::motion) >= 5; });
    sums = motion_sums(frames);
    QCOMPARE(sums.at(1).x, std::int64_t{-20});
    QCOMPARE(sums.at(1).y, std::int64_t{20});
  }

  void mouse_on_a_new_port_is_ignored_unless_asked() {
    for (const bool append : {false, true}) {
      LogCapture logs;
      FakeTestbed bed;
      const FakeDevice m = mouse_on_port(10, 1);
      QVERIFY2(bed.add(m), bed.error().c_str());
      LiveOptions options;
      options.append_new_mice = append;
      auto source = LiveSource::open({m.node()}, options);
      QVERIFY(source.ok());
      const FakeDevice other = mouse_on_port(11, 4);
      QVERIFY2(bed.add(other), bed.error().c_str());
      const auto frames = read_until(
          **source, [](const auto& f) { return count(f, FrameKind::device_added) >= 1; }, append ? 3000 : 400);
      QCOMPARE(count(frames, FrameKind::device_added), std::size_t(append ? 1 : 0));
      // Not a vacuous "nothing happened yet": the reader saw it and said why.
      if (!append) QVERIFY(logs.contains(LogLevel::info, "/dev/input/event11: new mouse \"Fake Mouse on port 4\" on port usb-0000:00:14.0-4 ignored"));
      QCOMPARE((*source)->devices().size(), std::size_t(append ? 2 : 1));
      if (append) QCOMPARE((*source)->devices()[1].port, std::string("usb-0000:00:14.0-4"));
    }
  }

  void grab_is_requested_only_when_asked() {
    // umockdev's EVIOCGRAB always succeeds (no EBUSY to test); what we can
    // check is that our code path issued it for every mouse.
    FakeTestbed bed;
    const FakeDevice a = mouse_on_port(10, 1), b = mouse_on_port(11, 2);
    QVERIFY(bed.add(a) && bed.add(b));
    {
      auto plain = LiveSource::open({a.node(), b.node()});
      QVERIFY(plain.ok());
      QVERIFY(!(*plain)->state(0).grab_requested && !(*plain)->state(1).grab_requested);
    }
    LogCapture logs;
    LiveOptions options;
    options.grab = true;
    auto grabbed = LiveSource::open({a.node(), b.node()}, options);
    QVERIFY(grabbed.ok());
    QVERIFY((*grabbed)->state(0).grab_requested && (*grabbed)->state(1).grab_requested);
    QVERIFY(logs.contains(LogLevel::debug, "/dev/input/event11: grabbed (EVIOCGRAB)"));
  }

  void permission_denied_names_the_group_and_the_rule() {
    FakeTestbed bed;
    const FakeDevice m = mouse_on_port(10, 1);
    QVERIFY2(bed.add(m), bed.error().c_str());
    // Root ignores file modes, so the open runs in a child as `nobody`; the
    // bed's directories are opened up so the node's mode is the only barrier.
    // (umockdev's ioctl sockets live in the bed too: connecting needs write access.)
    const std::string root = bed.root_dir();
    QCOMPARE(::chmod(root.c_str(), 0755), 0);
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.is_directory()) QCOMPARE(::chmod(entry.path().c_str(), 0755), 0);
      if (entry.is_socket()) QCOMPARE(::chmod(entry.path().c_str(), 0777), 0);
    }

    auto open_as_nobody = [&](mode_t mode) -> std::pair<int, std::string> {
      if (::chmod(bed.node_path(m).c_str(), mode) != 0) return {-1, "chmod failed"};
      int pipe_fds[2];
      if (::pipe(pipe_fds) != 0) return {-1, "pipe failed"};
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::close(pipe_fds[0]);
        std::string out = "setuid failed";
        int code = -1;
        if (::setgroups(0, nullptr) == 0 && ::setgid(65534) == 0 && ::setuid(65534) == 0) {
          LiveOptions o;
          o.watch_hotplug = false;
          auto s = LiveSource::open({m.node()}, o);
          code = s.ok() ? 0 : static_cast<int>(s.error().code) + 1;
          out = s.ok() ? "opened" : s.error().message;
        }
        out = std::to_string(code) + "|" + out;
        [[maybe_unused]] auto n = ::write(pipe_fds[1], out.data(), out.size());
        ::_exit(0);
      }
      ::close(pipe_fds[1]);
      std::string text;
      char buf[512];
      ssize_t n;
      while ((n = ::read(pipe_fds[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
      ::close(pipe_fds[0]);
      int status = 0;
      ::waitpid(pid, &status, 0);
      const auto bar = text.find('|');
      if (bar == std::string::npos) return {-1, text};
      return {std::stoi(text.substr(0, bar)), text.substr(bar + 1)};
    };

    // Control: readable node, same child, same user → it opens.
    const auto ok = open_as_nobody(0666);
    QVERIFY2(ok.first == 0, ok.second.c_str());

    const auto denied = open_as_nobody(0000);
    QCOMPARE(denied.first, static_cast<int>(Errc::permission_denied) + 1);
    const std::string& msg = denied.second;
    QVERIFY2(msg.starts_with("/dev/input/event10: permission denied"), msg.c_str());
    QVERIFY2(msg.find("'input' group") != std::string::npos, msg.c_str());
    QVERIFY2(msg.find("packaging/70-odomice.rules") != std::string::npos, msg.c_str());
    QVERIFY2(msg.find("/usr/lib/udev/rules.d/70-odomice.rules") != std::string::npos, msg.c_str());
    QVERIFY2(msg.find("root") == std::string::npos, msg.c_str());
    QVERIFY2(msg.find("errno") == std::string::npos, msg.c_str());
  }

  void stop_ends_the_stream() {
    FakeTestbed bed;
    const FakeDevice m = mouse_on_port(10, 1);
    QVERIFY(bed.add(m));
    auto source = LiveSource::open({m.node()});
    QVERIFY(source.ok());
    std::vector<Frame> buf(16);
    // Nothing injected: read() returns 0 after its timeout, not at the end.
    const auto before = monotonic_now_us();
    auto n = (*source)->read(buf);
    const auto waited_us = monotonic_now_us() - before;
    QVERIFY(n.ok());
    QCOMPARE(*n, std::size_t{0});
    QVERIFY(!(*source)->at_end());
    // 50 ms timeout; allow scheduling slack on a shared 2-core machine.
    QVERIFY2(waited_us >= 45'000 && waited_us < 500'000, qPrintable(QString::number(waited_us)));
    (*source)->stop();
    for (int i = 0; i < 20 && !(*source)->at_end(); ++i) QVERIFY((*source)->read(buf).ok());
    QVERIFY((*source)->at_end());
  }
};

QTEST_GUILESS_MAIN(TestLiveSource)
#include "tst_live_source.moc"
