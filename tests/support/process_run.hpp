// SPDX-License-Identifier: MIT
// process_run.hpp — run a program to completion from a test: exit code and
// both output streams, killed after a timeout (exit_code -1). The one runner
// the CLI-driving tests share (tests/support is on every Qt test's include
// path).
#pragma once

#include <QByteArray>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace odomice::test {

struct Run {
  int exit_code = -1;  // -1: crashed or timed out
  QByteArray out, err;
};

// PROGRAM ARGS, waited for up to `timeout_ms` (then killed: exit_code -1).
inline Run run_process(const QString& program, const QStringList& args, int timeout_ms = 20000) {
  QProcess p;
  p.start(program, args);
  Run r;
  if (!p.waitForFinished(timeout_ms)) {
    p.kill();
    p.waitForFinished();
    r.err = "timed out";
    return r;
  }
  r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

// A Run's output as text (UTF-8), for the tests that compare strings.
struct TextRun {
  int exit_code = -1;  // -1: crashed or timed out
  QString out, err;
};

inline TextRun as_text(const Run& r) { return {r.exit_code, QString::fromUtf8(r.out), QString::fromUtf8(r.err)}; }

}  // namespace odomice::test
