// SPDX-License-Identifier: MIT
// read_file.hpp — a whole file's bytes for a test that compares or parses
// what a program wrote (tests/support is on every Qt test's include path).
#pragma once

#include <QByteArray>
#include <QFile>
#include <QIODevice>
#include <QString>

namespace odomice::test {

// PATH's bytes; empty if it cannot be opened (the caller's comparison then
// fails on the content, which names what was expected).
inline QByteArray read_all(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll();
}

}  // namespace odomice::test
