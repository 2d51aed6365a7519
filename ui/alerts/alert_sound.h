// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The optional alert sound (Qt Multimedia QSoundEffect): a short tone when
// the compensation level rises (a single soft tone at caution, a two-tone
// chime at alert). The tones are generated in code as 16-bit PCM WAV files in
// a private temporary folder (no binary asset). Silent — and no error — when
// the machine has no audio output (a headless workstation, CI, offscreen).

#include "ui/alerts/compensation_monitor.h"

#include <QByteArray>
#include <QObject>
#include <QTemporaryDir>

#include <memory>
#include <optional>
#include <vector>

class QSoundEffect;

namespace armrehab::ui {

/// A mono 16-bit PCM WAV (RIFF) of `tonesHz` played one after the other, each
/// `toneS` long with 10 ms fades (no click), at `sampleRateHz`, peak
/// `amplitude` (0..1 of full scale). @throws std::invalid_argument for
/// non-positive durations/rates or an amplitude outside (0, 1].
QByteArray makeToneWav(const std::vector<double>& tonesHz, double toneS, int sampleRateHz = 22050,
                       double amplitude = 0.6);

class AlertSound : public QObject {
    Q_OBJECT
public:
    explicit AlertSound(QObject* parent = nullptr);
    ~AlertSound() override;

    /// Off by default only if the settings say so; the object starts enabled.
    void setEnabled(bool enabled) { m_enabled = enabled; }
    [[nodiscard]] bool isEnabled() const { return m_enabled; }
    /// Whether caution (not only alert) makes a sound (default true).
    void setCautionSoundEnabled(bool enabled) { m_cautionSound = enabled; }
    /// A level re-entered within this time does not sound again, s (default 5).
    void setMinRepeatS(double seconds) { m_minRepeatS = seconds; }

    /// True when an audio output exists and the sounds are loaded.
    [[nodiscard]] bool isAvailable() const;
    /// Sounds requested (enabled, level rose, not a repeat), audible or not.
    [[nodiscard]] int soundsRequested() const { return m_requested; }
    /// Of those, how many were actually handed to an audio device.
    [[nodiscard]] int soundsPlayed() const { return m_played; }

    /// Follows `monitor`'s levelChanged (nullptr disconnects).
    void setMonitor(CompensationMonitor* monitor);

public slots:
    /// Sounds for a rise to Caution or Alert (session time `tS` for the repeat rule).
    void onLevelChanged(armrehab::ui::AlertLevel level, double tS);

private:
    bool m_enabled = true;
    bool m_cautionSound = true;
    double m_minRepeatS = 5.0;
    int m_requested = 0;
    int m_played = 0;
    AlertLevel m_lastLevel = AlertLevel::Normal;
    std::optional<double> m_lastCautionS;
    std::optional<double> m_lastAlertS;
    QTemporaryDir m_dir;
    std::unique_ptr<QSoundEffect> m_caution;
    std::unique_ptr<QSoundEffect> m_alert;
    QMetaObject::Connection m_connection;
};

}  // namespace armrehab::ui
