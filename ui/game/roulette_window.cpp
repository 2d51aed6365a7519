// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/game/roulette_window.h"

#include <QEvent>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QScreen>
#include <QVBoxLayout>

namespace armrehab::ui {

RouletteWindow::RouletteWindow(QWidget* parent) : QWidget(parent, Qt::Window), m_view(new RouletteWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);
    setWindowTitle(tr("ArmRehab: roulette"));
    resize(m_view->sizeHint());
}

QScreen* RouletteWindow::patientScreen(const QList<QScreen*>& screens, QScreen* primary) {
    for (QScreen* s : screens) {
        if (s != nullptr && s != primary) return s;
    }
    return nullptr;
}

bool RouletteWindow::present() {
    QScreen* target = patientScreen(QGuiApplication::screens(), QGuiApplication::primaryScreen());
    if (target != nullptr) {
        setScreen(target);
        setGeometry(target->geometry());
        showFullScreen();
        return true;
    }
    showNormal();
    raise();
    return false;
}

void RouletteWindow::keyPressEvent(QKeyEvent* event) {
    // F11 toggles full screen; Esc leaves it (the patient's screen can be given back).
    if (event->key() == Qt::Key_F11) {
        isFullScreen() ? showNormal() : showFullScreen();
        return;
    }
    if (event->key() == Qt::Key_Escape && isFullScreen()) {
        showNormal();
        return;
    }
    QWidget::keyPressEvent(event);
}

void RouletteWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) setWindowTitle(tr("ArmRehab: roulette"));
    QWidget::changeEvent(event);
}

}  // namespace armrehab::ui
