// SPDX-License-Identifier: MIT
// Unit tests of the pose CSV columns (odomice/pose_csv.hpp): the per-mouse
// health words and the coasted flag come after every older column, and
// read_pose_csv reads files with and without them.
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>
#include <string>

#include "odomice/estimator.hpp"
#include "odomice/pose_csv.hpp"

using namespace odomice;

namespace {

// What PoseCsvWriter writes for `steps` of a run with `mice` calibrated mice.
std::string csv_of(std::size_t mice, const std::vector<Step>& steps) {
  std::FILE* f = std::tmpfile();
  PoseCsvWriter csv(f, mice);
  csv.write_header();
  for (const Step& s : steps) csv.write(s);
  std::string text(std::size_t(std::ftell(f)), '\0');
  std::rewind(f);
  const std::size_t n = std::fread(text.data(), 1, text.size(), f);
  std::fclose(f);
  text.resize(n);
  return text;
}

QStringList lines(const std::string& text) {
  return QString::fromStdString(text).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

Step step(double t_s, std::vector<MouseHealth> health, bool coasted) {
  Step s;
  s.t_s = t_s;
  s.pose = {0.25, -0.5, 0.125};
  s.twist = {0.001, 0.0, 0.0};
  s.duration_s = 0.01;
  const std::size_t k = health.size();
  s.residual_m.assign(k, 1e-5);
  s.outlier.assign(k, 0);
  for (std::size_t i = 0; i < k; ++i) s.outlier[i] = health[i] == MouseHealth::outlier;
  s.health = std::move(health);
  s.sensor_speed_mps.assign(k, 0.1);
  s.coasted = coasted;
  return s;
}

}  // namespace

class TestPoseCsv : public QObject {
  Q_OBJECT
 private slots:
  void health_and_coasted_follow_the_old_columns() {
    const std::string text = csv_of(3, {step(1.0, {MouseHealth::ok, MouseHealth::outlier, MouseHealth::silent}, false),
                                        step(1.01, {MouseHealth::saturated, MouseHealth::noisy, MouseHealth::removed}, true)});
    const QStringList rows = lines(text);
    QCOMPARE(rows.size(), 3);
    // The columns of before, in their order, then the new ones.
    QCOMPARE(rows[0], QStringLiteral("t_s,x_m,y_m,phi_rad,vx_m,vy_m,omega_rad,residual_m_0,residual_m_1,residual_m_2,"
                                     "outlier_0,outlier_1,outlier_2,health_0,health_1,health_2,coasted"));
    const QStringList first = rows[1].split(QLatin1Char(','));
    const QStringList second = rows[2].split(QLatin1Char(','));
    QCOMPARE(first.size(), rows[0].count(QLatin1Char(',')) + 1);
    QCOMPARE(second.size(), first.size());
    QCOMPARE(first.mid(10, 3), (QStringList{QStringLiteral("0"), QStringLiteral("1"), QStringLiteral("0")}));
    QCOMPARE(first.mid(13), (QStringList{QStringLiteral("ok"), QStringLiteral("outlier"), QStringLiteral("silent"),
                                        QStringLiteral("0")}));
    QCOMPARE(second.mid(13), (QStringList{QStringLiteral("saturated"), QStringLiteral("noisy"),
                                         QStringLiteral("removed"), QStringLiteral("1")}));
  }

  void every_health_state_has_its_word() {
    // The words are the JSON status enum's (docs/remote-protocol.md): a
    // script can read both with one table.
    const std::vector<MouseHealth> all{MouseHealth::ok,      MouseHealth::outlier, MouseHealth::silent,
                                       MouseHealth::dropped, MouseHealth::removed, MouseHealth::saturated,
                                       MouseHealth::noisy};
    const QStringList row = lines(csv_of(all.size(), {step(2.0, all, false)}))[1].split(QLatin1Char(','));
    QCOMPARE(row.mid(7 + 2 * int(all.size()), int(all.size())),
             (QStringList{QStringLiteral("ok"), QStringLiteral("outlier"), QStringLiteral("silent"),
                          QStringLiteral("dropped"), QStringLiteral("removed"), QStringLiteral("saturated"),
                          QStringLiteral("noisy")}));
  }

  void a_step_shorter_than_the_mice_writes_ok() {
    // A Step whose per-mouse vectors are short (a hand-made one) still gives
    // full rows: missing mice read as ok, not as garbage.
    Step s;
    s.t_s = 3.0;
    const QStringList row = lines(csv_of(2, {s}))[1].split(QLatin1Char(','));
    QCOMPARE(row.size(), 7 + 2 * 3 + 1);  // 7 + 2 mice × (residual, outlier, health) + coasted
    QCOMPARE(row.mid(11), (QStringList{QStringLiteral("ok"), QStringLiteral("ok"), QStringLiteral("0")}));
  }

  void read_pose_csv_reads_old_and_new_files() {
    QTemporaryDir dir;
    const std::string now = dir.filePath(QStringLiteral("new.csv")).toStdString();
    const std::string old = dir.filePath(QStringLiteral("old.csv")).toStdString();
    const std::string text = csv_of(2, {step(1.0, {MouseHealth::ok, MouseHealth::noisy}, false),
                                        step(1.01, {MouseHealth::silent, MouseHealth::ok}, true)});
    for (const auto& [path, body] :
         {std::pair{now, text},
          std::pair{old, std::string("t_s,x_m,y_m,phi_rad,vx_m,vy_m,omega_rad,residual_m_0,residual_m_1,outlier_0,outlier_1\n"
                                     "1.000000,0.25,-0.5,0.125,0.001,0,0,1e-05,1e-05,0,0\n"
                                     "1.010000,0.25,-0.5,0.125,0.001,0,0,1e-05,1e-05,0,0\n")}}) {
      std::FILE* f = std::fopen(path.c_str(), "w");
      std::fputs(body.c_str(), f);
      std::fclose(f);
      const auto poses = read_pose_csv(path);
      QVERIFY2(poses.ok(), poses.ok() ? "" : poses.error().message.c_str());
      QCOMPARE(poses->size(), std::size_t(2));
      QCOMPARE(poses->back().t_s, 1.01);
      QCOMPARE(poses->back().pose.x_m, 0.25);
      QCOMPARE(poses->back().pose.phi_rad, 0.125);
    }
  }
};

QTEST_GUILESS_MAIN(TestPoseCsv)
#include "tst_pose_csv.moc"
