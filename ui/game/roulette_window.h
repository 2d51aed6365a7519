// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The patient's window for the roulette: full screen on a second monitor when
// one is attached (the therapist keeps the first), otherwise a normal window.
// To embed the game in a tab instead, use RouletteWidget directly.

#include "ui/game/roulette_widget.h"

#include <QList>
#include <QWidget>

class QScreen;

namespace armrehab::ui {

class RouletteWindow : public QWidget {
    Q_OBJECT
public:
    explicit RouletteWindow(QWidget* parent = nullptr);

    [[nodiscard]] RouletteWidget* view() const noexcept { return m_view; }

    /// The screen for the patient: the first screen that is not `primary`,
    /// or null when there is only one (or none).
    [[nodiscard]] static QScreen* patientScreen(const QList<QScreen*>& screens, QScreen* primary);

    /// Shows the window: full screen on patientScreen(QGuiApplication::screens(),
    /// primaryScreen()) when there is one, otherwise a normal window on the
    /// current screen. Returns true when it went full screen.
    bool present();

protected:
    void keyPressEvent(QKeyEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    RouletteWidget* m_view;
};

}  // namespace armrehab::ui
