// SPDX-License-Identifier: MIT
// Security properties (issue 8) that a test can check:
//  - paths inside files are never opened: a calibration's mice[].device.node
//    (and name/port) only match devices; `odomice info`, `track`, `export`,
//    `udev-rule` and `simulate --mice` given such a calibration must not
//    open the file it names (watched with inotify IN_OPEN / IN_ACCESS);
//  - text from a file cannot become udev rule keys: `odomice udev-rule`
//    (whose output is installed as root) refuses a port with quotes or
//    glob characters, and a name holding a newline stays inside a comment;
//  - the pose CSV reader bounds its line length instead of growing a line
//    as long as the file (kPoseCsvMaxLineBytes).
// No root is needed to run any of this (the test runs the CLI as the
// current user); device access itself is the udev rule's and the `input`
// group's business, see packaging/70-odomice.rules.
#include <sys/inotify.h>
#include <unistd.h>

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>
#include <fstream>
#include <string>

#include "odomice/calibration_file.hpp"
#include "odomice/pose_csv.hpp"
#include "odomice/recording.hpp"
#include "process_run.hpp"

using namespace odomice;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

odomice::test::Run odomice_cli(const QStringList& args) {
  return odomice::test::run_process(QStringLiteral(ODOMICE_CLI), args, 60000);
}

// Watches one folder for opens/reads of the files in it.
class OpenWatch {
 public:
  explicit OpenWatch(const std::string& dir) : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    if (fd_ >= 0) wd_ = inotify_add_watch(fd_, dir.c_str(), IN_OPEN | IN_ACCESS);
  }
  ~OpenWatch() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return fd_ >= 0 && wd_ >= 0; }
  // Names of the files opened or read since the last call.
  std::string touched() {
    std::string names;
    alignas(inotify_event) char buf[4096];
    for (;;) {
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) return names;
      for (ssize_t i = 0; i < n;) {
        const auto* ev = reinterpret_cast<const inotify_event*>(buf + i);
        if (ev->len > 0) names += std::string(ev->name) + " ";
        i += static_cast<ssize_t>(sizeof(inotify_event) + ev->len);
      }
    }
  }

 private:
  int fd_;
  int wd_ = -1;
};

// One straight push of 2 mice, 125 Hz, as RecordingWriter writes it.
Status write_recording(const std::string& path) {
  std::vector<DeviceInfo> devices(2);
  for (std::size_t d = 0; d < 2; ++d) {
    devices[d].node = "/dev/input/event" + std::to_string(5 + d);
    devices[d].name = "Mouse " + std::to_string(d);
    devices[d].phys = "usb-0000:00:14.0-" + std::to_string(d + 1) + "/input0";
    devices[d].port = "usb-0000:00:14.0-" + std::to_string(d + 1);
    devices[d].bustype = 3;
  }
  auto w = RecordingWriter::create(path, devices);
  if (!w) return std::move(w).error();
  for (int k = 0; k < 100; ++k)
    for (DeviceIndex d = 0; d < 2; ++d)
      if (Status s = (*w)->write(Frame{1'000'000 + k * 8000 + d * 100, d, FrameKind::motion, 0, -20}); !s) return s;
  return (*w)->close();
}

// A JSON string literal of `s` (quotes, backslashes and control bytes escaped).
std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(c));
      out += b;
    } else {
      out += c;
    }
  }
  return out + '"';
}

// Built by appending to one string, not as a chain of `string&& + "..."`:
// GCC 12 at -O2 follows each link's move constructor into its copy from a
// short string's inline buffer (dead: these strings are longer) and warns
// -Warray-bounds on it, a false positive.
std::string calibration_json(const std::string& node0, const std::string& port0, const std::string& name0) {
  std::string json = R"({"format":"odomice-calibration","version":1,"surface":"test","mice":[)"
                     R"({"device":{"port":)";
  json += json_quote(port0);
  json += R"(,"name":)";
  json += json_quote(name0);
  json += R"(,"node":)";
  json += json_quote(node0);
  json += R"(},"theta_rad":0,"position_m":[0,0.05],"counts_per_m":[10000,10000]},)"
          R"({"device":{"port":"usb-0000:00:14.0-2","node":"/dev/input/event6"},)"
          R"("theta_rad":0,"position_m":[0,-0.05],"counts_per_m":[10000,10000]}]})";
  return json;
}

}  // namespace

class TestFaultsSecurity : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* name) const { return dir_.filePath(QLatin1String(name)).toStdString(); }

 private slots:
  void paths_inside_a_calibration_are_never_opened() {
    // The decoy lives in its own watched folder; the calibration names it
    // as the first mouse's node. Every command below reads the calibration
    // and must leave the decoy alone.
    QTemporaryDir decoy_dir;
    const std::string decoy = decoy_dir.filePath(QStringLiteral("decoy-node")).toStdString();
    write_text(decoy, "not a device\n");
    const std::string cal = path("decoy.json");
    write_text(cal, calibration_json(decoy, "usb-0000:00:14.0-1", "Mouse 0"));
    const std::string rec = path("push.yaml");
    const Status written = write_recording(rec);
    QVERIFY2(written.ok(), written.ok() ? "" : written.error().message.c_str());
    OpenWatch watch(decoy_dir.path().toStdString());
    QVERIFY(watch.ok());
    (void)watch.touched();

    const QString c = QString::fromStdString(cal), r = QString::fromStdString(rec);
    const std::vector<QStringList> commands{
        {QStringLiteral("info"), r},
        {QStringLiteral("track"), QStringLiteral("--params"), c, r},
        {QStringLiteral("export"), QStringLiteral("--format"), QStringLiteral("c-header"), c, QStringLiteral("-o"),
         QString::fromStdString(path("cal.h"))},
        {QStringLiteral("udev-rule"), c},
        {QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("forward"), QStringLiteral("--mice"),
         c, QStringLiteral("-o"), QString::fromStdString(path("sim.yaml"))},
    };
    for (const QStringList& args : commands) {
      const odomice::test::Run run = odomice_cli(args);
      QVERIFY2(run.exit_code == 0, qPrintable(args.join(QLatin1Char(' ')) + QStringLiteral(": ") +
                                              QString::fromUtf8(run.err)));
      const std::string touched = watch.touched();
      QVERIFY2(touched.empty(), qPrintable(args.join(QLatin1Char(' ')) + QStringLiteral(" opened ") +
                                           QString::fromStdString(touched)));
    }
    // The watch works: reading the decoy ourselves is seen.
    std::ifstream(decoy).get();
    QVERIFY(watch.touched().find("decoy-node") != std::string::npos);
  }

  void udev_rule_text_from_a_file_cannot_become_rule_keys_data() {
    QTest::addColumn<QString>("port");
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("exit_code");
    // A quote would close ATTRS{phys}=="..." and start keys of its own.
    QTest::newRow("quote in port") << QStringLiteral("usb-1\", RUN+=\"/bin/sh -c id")
                                   << QStringLiteral("Mouse") << 2;
    QTest::newRow("glob in port") << QStringLiteral("usb-*") << QStringLiteral("Mouse") << 2;
    QTest::newRow("newline in port") << QStringLiteral("usb-1\nRUN+=\"/bin/true\"") << QStringLiteral("Mouse") << 2;
    // Names only appear in comments: a newline must not end the comment.
    QTest::newRow("newline in name") << QStringLiteral("usb-0000:00:14.0-1")
                                     << QStringLiteral("Mouse\nRUN+=\"/bin/true\"") << 0;
  }
  void udev_rule_text_from_a_file_cannot_become_rule_keys() {
    QFETCH(QString, port);
    QFETCH(QString, name);
    QFETCH(int, exit_code);
    const std::string cal = path("hostile.json");
    write_text(cal, calibration_json("/dev/input/event5", port.toStdString(), name.toStdString()));
    const odomice::test::Run run = odomice_cli({QStringLiteral("udev-rule"), QString::fromStdString(cal)});
    QVERIFY2(run.exit_code == exit_code, run.err.constData());
    // Every line is a comment or one of the rule's own key lines; none
    // outside a comment says RUN.
    for (const QByteArray& line : run.out.split('\n')) {
      QVERIFY2(line.startsWith('#') || !line.contains("RUN"), line.constData());
      QVERIFY2(line.isEmpty() || line.startsWith('#') || line.startsWith("KERNEL==\"event*|mouse*\", ATTRS{phys}==\"usb-") ||
                   line.startsWith("ACTION==") || line.startsWith("SUBSYSTEM!=") || line.startsWith("LABEL="),
               line.constData());
    }
  }

  void pose_csv_lines_are_bounded() {
    // A CSV without newlines, 4 MiB long: refused at its first line's bound,
    // naming the line, instead of read into one string.
    const std::string huge = path("huge.csv");
    write_text(huge, "t_s,x_m,y_m,phi_rad\n" + std::string(4u << 20, '1'));
    const auto r = read_pose_csv(huge);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, Errc::parse_error);
    QVERIFY2(r.error().message == huge + ":2: line longer than " + std::to_string(kPoseCsvMaxLineBytes) +
                                      " bytes (not a pose CSV?)",
             r.error().message.c_str());
    // A header beyond the bound too.
    std::string long_header(kPoseCsvMaxLineBytes + 1, 't');
    long_header += '\n';  // appended, not `string(...) + "\n"`: see calibration_json
    write_text(huge, long_header);
    const auto h = read_pose_csv(huge);
    QVERIFY2(!h.ok() && h.error().message.starts_with(huge + ":1: line longer than"), h.error().message.c_str());
    // At the bound exactly, a line is read; CRLF and a missing final newline too.
    std::string row = "1.5,0.25,-0.5,0.125";
    row += std::string(kPoseCsvMaxLineBytes - row.size(), ' ');
    write_text(huge, "t_s,x_m,y_m,phi_rad\r\n" + row + "\n2,1,2,3\r\n3,4,5,6");
    const auto ok = read_pose_csv(huge);
    QVERIFY2(ok.ok(), ok.ok() ? "" : ok.error().message.c_str());
    QCOMPARE(ok->size(), std::size_t(3));
    QCOMPARE((*ok)[0].pose.y_m, -0.5);
    QCOMPARE((*ok)[1].pose.phi_rad, 3.0);
    QCOMPARE((*ok)[2].t_s, 3.0);
    QCOMPARE((*ok)[2].pose.phi_rad, 6.0);
  }
};

QTEST_GUILESS_MAIN(TestFaultsSecurity)
#include "tst_faults_security.moc"
