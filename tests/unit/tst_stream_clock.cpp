// SPDX-License-Identifier: MIT
// StreamClock (odomice/stream_clock.hpp): "now" on the frames' clock is the
// newest stamp + the wall time since it was read − the margin. Wall times
// are passed in, so the expected values are exact integers (µs); one test
// uses the real steady clock, bounded below exactly and above loosely.
#include <QTest>

#include <cstdlib>
#include <thread>

#include "odomice/stream_clock.hpp"

using odomice::monotonic_now_us;
using odomice::StreamClock;
using namespace std::chrono_literals;

class TestStreamClock : public QObject {
  Q_OBJECT
 private slots:
  void unknown_until_a_frame() {
    StreamClock clock;
    QVERIFY(!clock.known());
    clock.saw(0, StreamClock::WallClock::time_point{});
    QVERIFY(clock.known());
  }

  // The stamps need not be on this machine's clock (a replayed file's 5.1 s
  // while the steady clock reads hours): only the wall time elapsed counts.
  void newest_stamp_plus_wall_time_since_read() {
    const auto t0 = StreamClock::WallClock::time_point{} + 3h;
    StreamClock clock;
    clock.saw(5'100'000, t0);
    QCOMPARE(clock.now_us(t0), std::int64_t{5'100'000});
    QCOMPARE(clock.now_us(t0 + 37ms), std::int64_t{5'137'000});
    QCOMPARE(clock.now_us(t0 + 1999ns), std::int64_t{5'100'001});  // whole µs, truncated
  }

  // A frame older than the newest (another mouse's, read a round later)
  // neither moves the stamp back nor restarts the wall time; an equal or
  // newer one does both.
  void older_stamps_are_ignored() {
    const auto t0 = StreamClock::WallClock::time_point{} + 1h;
    StreamClock clock;
    clock.saw(10'000, t0);
    clock.saw(9'000, t0 + 5ms);
    QCOMPARE(clock.now_us(t0 + 20ms), std::int64_t{30'000});
    clock.saw(10'000, t0 + 10ms);
    QCOMPARE(clock.now_us(t0 + 20ms), std::int64_t{20'000});
    clock.saw(12'000, t0 + 15ms);
    QCOMPARE(clock.now_us(t0 + 20ms), std::int64_t{17'000});
  }

  void margin_holds_now_back() {
    const auto t0 = StreamClock::WallClock::time_point{} + 1h;
    StreamClock clock(200'000);
    clock.saw(1'000'000, t0);
    QCOMPARE(clock.now_us(t0 + 50ms), std::int64_t{850'000});
    QCOMPARE(clock.now_us(t0 + 300ms), std::int64_t{1'100'000});
  }

  // The overloads without a wall time read the steady clock: after a 20 ms
  // sleep "now" is at least 20 ms on; the 5 s upper bound only catches a
  // wrong unit (ns or ms instead of µs) on a loaded machine.
  void real_wall_clock() {
    StreamClock clock;
    clock.saw(7'000'000);
    std::this_thread::sleep_for(20ms);
    const std::int64_t elapsed_us = clock.now_us() - 7'000'000;
    QVERIFY2(elapsed_us >= 20'000 && elapsed_us < 5'000'000, qPrintable(QString::number(elapsed_us)));
  }

  // monotonic_now_us() is CLOCK_MONOTONIC, the clock StreamClock's wall
  // time (std::chrono::steady_clock on Linux) also reads: the two agree to
  // well within a second (the bound only allows for a descheduled thread),
  // and it moves on by at least a 20 ms sleep.
  void monotonic_now_is_the_steady_clock() {
    using std::chrono::duration_cast;
    using std::chrono::microseconds;
    const std::int64_t before_us = monotonic_now_us();
    const std::int64_t steady_us = duration_cast<microseconds>(StreamClock::WallClock::now().time_since_epoch()).count();
    QVERIFY2(std::abs(steady_us - before_us) < 1'000'000, qPrintable(QString::number(steady_us - before_us)));
    std::this_thread::sleep_for(20ms);
    QVERIFY(monotonic_now_us() - before_us >= 20'000);
  }
};

QTEST_GUILESS_MAIN(TestStreamClock)
#include "tst_stream_clock.moc"
