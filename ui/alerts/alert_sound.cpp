// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/alerts/alert_sound.h"

#include <QAudioDevice>
#include <QFile>
#include <QMediaDevices>
#include <QSoundEffect>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace armrehab::ui {
namespace {

void putU32(QByteArray& b, quint32 v) {
    for (int i = 0; i < 4; ++i) b.append(static_cast<char>((v >> (8 * i)) & 0xFFu));
}
void putU16(QByteArray& b, quint16 v) {
    b.append(static_cast<char>(v & 0xFFu));
    b.append(static_cast<char>((v >> 8) & 0xFFu));
}

std::unique_ptr<QSoundEffect> loadEffect(const QString& path, const QByteArray& wav, const QAudioDevice& device) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(wav) != wav.size()) return nullptr;
    file.close();
    auto effect = std::make_unique<QSoundEffect>(device);
    effect->setSource(QUrl::fromLocalFile(path));
    effect->setVolume(0.8f);
    return effect;
}

}  // namespace

QByteArray makeToneWav(const std::vector<double>& tonesHz, double toneS, int sampleRateHz, double amplitude) {
    if (tonesHz.empty() || !(toneS > 0.0) || sampleRateHz <= 0 || !(amplitude > 0.0 && amplitude <= 1.0))
        throw std::invalid_argument("makeToneWav: expected tones, a duration > 0 s, a rate > 0 Hz and an amplitude "
                                    "in (0, 1], got " + std::to_string(tonesHz.size()) + " tones, " +
                                    std::to_string(toneS) + " s, " + std::to_string(sampleRateHz) + " Hz, " +
                                    std::to_string(amplitude));
    const auto perTone = static_cast<qsizetype>(std::lround(toneS * sampleRateHz));
    const auto fade = std::max<qsizetype>(1, sampleRateHz / 100);  // 10 ms
    const qsizetype samples = perTone * static_cast<qsizetype>(tonesHz.size());
    QByteArray wav;
    wav.reserve(44 + 2 * samples);
    wav.append("RIFF");
    putU32(wav, static_cast<quint32>(36 + 2 * samples));
    wav.append("WAVEfmt ");
    putU32(wav, 16);                                        // fmt chunk size
    putU16(wav, 1);                                         // PCM
    putU16(wav, 1);                                         // mono
    putU32(wav, static_cast<quint32>(sampleRateHz));
    putU32(wav, static_cast<quint32>(2 * sampleRateHz));    // byte rate
    putU16(wav, 2);                                         // block align
    putU16(wav, 16);                                        // bits per sample
    wav.append("data");
    putU32(wav, static_cast<quint32>(2 * samples));
    for (double f : tonesHz) {
        for (qsizetype i = 0; i < perTone; ++i) {
            const double envelope = std::min({1.0, static_cast<double>(i) / static_cast<double>(fade),
                                              static_cast<double>(perTone - 1 - i) / static_cast<double>(fade)});
            const double x = amplitude * envelope * std::sin(2.0 * std::numbers::pi * f * static_cast<double>(i) /
                                                             sampleRateHz);
            putU16(wav, static_cast<quint16>(static_cast<qint16>(std::lround(x * 32767.0))));
        }
    }
    return wav;
}

AlertSound::AlertSound(QObject* parent) : QObject(parent) {
    // No output device: no QSoundEffect at all, so nothing tries to open one.
    const QAudioDevice device = QMediaDevices::defaultAudioOutput();
    if (device.isNull() || !m_dir.isValid()) return;
    m_caution = loadEffect(m_dir.filePath(QStringLiteral("caution.wav")), makeToneWav({660.0}, 0.25), device);
    m_alert = loadEffect(m_dir.filePath(QStringLiteral("alert.wav")), makeToneWav({880.0, 660.0, 880.0}, 0.18),
                         device);
}

AlertSound::~AlertSound() = default;

bool AlertSound::isAvailable() const { return m_caution != nullptr && m_alert != nullptr; }

void AlertSound::setMonitor(CompensationMonitor* monitor) {
    disconnect(m_connection);
    if (monitor != nullptr) m_lastLevel = monitor->level();  // rises are counted from the monitor's level
    if (monitor != nullptr)
        m_connection = connect(monitor, &CompensationMonitor::levelChanged, this, &AlertSound::onLevelChanged);
}

void AlertSound::onLevelChanged(AlertLevel level, double tS) {
    const bool rose = static_cast<int>(level) > static_cast<int>(m_lastLevel);
    m_lastLevel = level;
    if (!rose || !m_enabled) return;
    if (level == AlertLevel::Caution && !m_cautionSound) return;
    std::optional<double>& last = level == AlertLevel::Alert ? m_lastAlertS : m_lastCautionS;
    if (last && tS >= *last && tS - *last < m_minRepeatS) return;
    last = tS;
    ++m_requested;
    QSoundEffect* effect = level == AlertLevel::Alert ? m_alert.get() : m_caution.get();
    if (effect == nullptr) return;  // silent: no audio output
    effect->play();
    ++m_played;
}

}  // namespace armrehab::ui
