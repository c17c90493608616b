// odomice-gui — the desktop application. Thin: builds the main window.
#include <QApplication>

#include "main_window.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("odomice"));
  odomice::ui::MainWindow window;
  window.show();
  return QApplication::exec();
}
