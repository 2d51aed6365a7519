// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/shimmer/shimmer_driver.h"

#include <QBluetoothLocalDevice>
#include <QBluetoothSocket>
#include <QBluetoothUuid>
#include <QSerialPort>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace armrehab::devices {

using namespace shimmer;

namespace {
QString hex(std::uint8_t b) { return QStringLiteral("0x%1").arg(b, 2, 16, QLatin1Char('0')).toUpper().replace(QLatin1String("0X"), QLatin1String("0x")); }
}  // namespace

ShimmerDriver::ShimmerDriver(ShimmerConfig config, QObject* parent) : QObject(parent), m_config(config) {
    qRegisterMetaType<ShimmerSample>();
    m_elapsed.start();
    m_commandTimer.setSingleShot(true);
    connect(&m_commandTimer, &QTimer::timeout, this, &ShimmerDriver::onCommandTimeout);
    m_reconnectTimer.setSingleShot(true);
    connect(&m_reconnectTimer, &QTimer::timeout, this, &ShimmerDriver::openLink);
    m_pingTimer.setSingleShot(true);
    connect(&m_pingTimer, &QTimer::timeout, this, &ShimmerDriver::sendPing);
    m_blinkTimer.setSingleShot(true);
    connect(&m_blinkTimer, &QTimer::timeout, this, &ShimmerDriver::sendLedToggle);
    m_calibration = defaultDeviceCalibration(Generation::Gen1, m_configBytes);
}

ShimmerDriver::~ShimmerDriver() { closeLink(); }

std::uint32_t ShimmerDriver::sensorsForRole(ShimmerRole role) {
    return role == ShimmerRole::UpperArm ? (sensor::kLnAccel | sensor::kVBatt)
                                         : (sensor::kLnAccel | sensor::kGyro | sensor::kMag | sensor::kVBatt);
}

void ShimmerDriver::setState(State s) {
    if (s == m_state) return;
    m_state = s;
    emit stateChanged(s);
}

void ShimmerDriver::connectSerial(const QString& path) {
    m_serialPath = path;
    m_useBluetooth = false;
    m_wantConnected = true;
    m_everStreamed = false;
    m_retryAttempt = 0;
    openLink();
}

void ShimmerDriver::connectBluetooth(const QBluetoothAddress& address, quint16 channel) {
    m_btAddress = address;
    m_btChannel = channel;
    m_useBluetooth = true;
    m_wantConnected = true;
    m_everStreamed = false;
    m_retryAttempt = 0;
    openLink();
}

void ShimmerDriver::openLink() {
    if (!m_wantConnected) return;
    setState(m_everStreamed ? State::Reconnecting : State::Connecting);
    if (m_useBluetooth) {
        if (QBluetoothLocalDevice::allDevices().isEmpty()) {
            // Without an adapter BlueZ cannot connect; say so at once instead of timing out.
            QTimer::singleShot(0, this, [this] {
                onLinkError(QStringLiteral("no Bluetooth adapter on this machine: cannot connect to %1").arg(m_btAddress.toString()));
            });
            return;
        }
        auto socket = std::make_unique<QBluetoothSocket>(QBluetoothServiceInfo::RfcommProtocol);
        QBluetoothSocket* s = socket.get();
        connect(s, &QBluetoothSocket::connected, this, &ShimmerDriver::onLinkUp);
        connect(s, &QBluetoothSocket::errorOccurred, this, [this, s](QBluetoothSocket::SocketError) {
            onLinkError(QStringLiteral("Bluetooth %1: %2").arg(m_btAddress.toString(), s->errorString()));
        });
        connect(s, &QBluetoothSocket::disconnected, this, [this] {
            onLinkError(QStringLiteral("Bluetooth %1: disconnected").arg(m_btAddress.toString()));
        });
        attach(s);
        m_ownedIo = std::move(socket);
        if (m_btChannel != 0) {
            s->connectToService(m_btAddress, m_btChannel);
        } else {
            s->connectToService(m_btAddress, QBluetoothUuid(QBluetoothUuid::ServiceClassUuid::SerialPort));
        }
        return;
    }
    auto port = std::make_unique<QSerialPort>();
    port->setPortName(m_serialPath);
    if (!port->open(QIODevice::ReadWrite)) {
        const QString why = QStringLiteral("cannot open %1: %2").arg(m_serialPath, port->errorString());
        QTimer::singleShot(0, this, [this, why] { onLinkError(why); });
        return;
    }
    QSerialPort* p = port.get();
    connect(p, &QSerialPort::errorOccurred, this, [this, p](QSerialPort::SerialPortError e) {
        if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
        onLinkError(QStringLiteral("%1: %2").arg(m_serialPath, p->errorString()));
    });
    attach(p);
    m_ownedIo = std::move(port);
    p->clear(QSerialPort::Input);  // flush input (§5 step 1)
    QTimer::singleShot(0, this, &ShimmerDriver::onLinkUp);
}

void ShimmerDriver::attach(QIODevice* io) {
    m_io = io;
    connect(io, &QIODevice::readyRead, this, &ShimmerDriver::onReadyRead);
}

void ShimmerDriver::absorbDecoderStats() {
    const StreamStats& s = m_decoder.stats();
    m_decoderBase.skippedBytes += s.skippedBytes;
    m_decoderBase.crcErrors += s.crcErrors;
    m_decoder = StreamDecoder();
}

void ShimmerDriver::onLinkUp() {
    if (!m_io) return;
    setState(State::Configuring);
    absorbDecoderStats();
    m_rebase = m_haveGlobal;
    m_packetsThisLink = 0;
    m_ping = {};
    m_commands.clear();
    m_inFlight = false;
    buildSequence();
    sendNext();
}

void ShimmerDriver::closeLink() {
    m_commandTimer.stop();
    m_pingTimer.stop();
    m_ping = {};
    m_commands.clear();
    m_inFlight = false;
    if (QIODevice* io = m_io.data()) {
        disconnect(io, nullptr, this, nullptr);
        io->close();
    }
    m_io = nullptr;
    // The device may be closing from inside its own signal: delete it later.
    if (m_ownedIo) m_ownedIo.release()->deleteLater();
}

void ShimmerDriver::disconnectDevice() {
    if (blinking()) endBlink(false, QStringLiteral("the link was closed during the blink"));
    m_wantConnected = false;
    m_reconnectTimer.stop();
    if (m_io && m_state == State::Streaming) {
        writeBytes({op::kStopStreaming});
        if (auto* port = qobject_cast<QSerialPort*>(m_io.data())) port->flush();
    }
    closeLink();
    setState(State::Disconnected);
}

void ShimmerDriver::onLinkError(const QString& message) {
    if (m_state == State::Disconnected || m_state == State::Failed) return;
    if (m_state == State::Reconnecting && !m_io) {
        // The reopen itself failed: keep backing off.
        m_lastError = message;
        closeLink();
        scheduleReconnect();
        return;
    }
    const bool wasStreaming = m_state == State::Streaming;
    m_lastError = message;
    if (blinking()) endBlink(false, QStringLiteral("the link was lost during the blink: %1").arg(message));
    closeLink();
    if (wasStreaming) emit linkLost();
    if (m_config.autoReconnect && m_wantConnected && m_everStreamed) {
        scheduleReconnect();
    } else {
        setState(State::Failed);
        emit errorOccurred(message);
    }
}

void ShimmerDriver::scheduleReconnect() {
    setState(State::Reconnecting);
    ++m_stats.reconnectAttempts;
    // During a session a short fixed period first: the exponential back-off (8 s
    // at its longest) let samples resume up to seconds after the unit was back.
    const long long attempt = m_retryAttempt++;
    const int delayMs = retryDelayMs(m_config, attempt);
    m_stats.lastRetryDelayMs = delayMs;
    m_reconnectTimer.start(delayMs);
    emit reconnectScheduled(static_cast<int>(std::min<long long>(attempt, std::numeric_limits<int>::max())), delayMs);
}

int ShimmerDriver::retryDelayMs(const ShimmerConfig& config, long long attempt) {
    attempt = std::max(0LL, attempt);
    const long long period = std::max(1, config.sessionRetryMs);
    const long long fixedAttempts = (std::max(0, config.sessionRetryForMs) + period - 1) / period;
    if (attempt < fixedAttempts) return static_cast<int>(period);
    const long long k = attempt - fixedAttempts;  // 0: the first back-off
    const int maxMs = std::max(1, config.reconnectMaxMs);
    long long delay = std::max(1, config.reconnectInitialMs);
    for (long long i = 0; i < k && delay < maxMs; ++i) delay *= 2;
    return static_cast<int>(std::min<long long>(delay, maxMs));
}

void ShimmerDriver::fail(const QString& message) {
    m_lastError = message;
    if (blinking()) endBlink(false, QStringLiteral("the link failed during the blink: %1").arg(message));
    if (m_config.autoReconnect && m_wantConnected && m_everStreamed) {
        closeLink();
        emit errorOccurred(message);
        scheduleReconnect();
        return;
    }
    closeLink();
    setState(State::Failed);
    emit errorOccurred(message);
}

void ShimmerDriver::writeBytes(const std::vector<std::uint8_t>& bytes) {
    if (!m_io) return;
    m_io->write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
    // Out now, not at the next turn of the event loop: a round trip is timed from here.
    if (auto* port = qobject_cast<QSerialPort*>(m_io.data())) port->flush();
    if (m_capture) m_capture->write(CaptureRecord::Direction::HostToDevice, static_cast<std::uint64_t>(m_captureClock.nsecsElapsed()), bytes);
}

void ShimmerDriver::queue(Command c) { m_commands.push_back(std::move(c)); }

void ShimmerDriver::sendNext() {
    if (m_inFlight || m_commands.empty() || !m_io) return;
    Command& c = m_commands.front();
    m_decoder.setAckHint(c.reply == 0 ? StreamDecoder::AckHint::BareAck : StreamDecoder::AckHint::Reply);
    m_decoder.setExpectedReply(c.reply == op::kInstream ? 0 : c.reply);
    if (!c.bytes.empty() && c.bytes[0] == op::kSetCrc) m_decoder.setCrcBytes(c.bytes[1]);  // its own ACK carries the CRC
    m_inFlight = true;
    ++c.attempts;
    // Stamped before the bytes leave: a round trip timed from after the write
    // (the flush, the capture file, a preemption by the woken reader on a busy
    // machine) came out short, even negative, and the least round trip took it
    // (the upper arm 3.6 ms late with both cores busy, issue 11).
    c.sentAtS = nowS();
    writeBytes(c.bytes);
    m_commandTimer.start(m_config.commandTimeoutMs);
}

void ShimmerDriver::onCommandTimeout() {
    if (!m_inFlight || m_commands.empty()) return;
    Command& c = m_commands.front();
    m_inFlight = false;
    if (c.attempts < c.maxAttempts) {
        sendNext();
        return;
    }
    if (c.failed) {
        Command done = std::move(c);
        m_commands.pop_front();
        m_decoder.setAckHint(StreamDecoder::AckHint::BareAck);
        done.failed(QStringLiteral("the Shimmer did not acknowledge %1 within %2 ms").arg(done.name).arg(m_config.commandTimeoutMs));
        sendNext();
        return;
    }
    if (c.optional) {
        m_commands.pop_front();
        m_decoder.setAckHint(StreamDecoder::AckHint::BareAck);
        sendNext();
        return;
    }
    fail(QStringLiteral("Shimmer did not answer %1 (%2) within %3 ms, twice")
             .arg(c.name, hex(c.bytes.empty() ? 0 : c.bytes[0]))
             .arg(m_config.commandTimeoutMs));
}

void ShimmerDriver::completeCommand(const StreamEvent& ev) {
    if (!m_inFlight || m_commands.empty()) return;
    Command& c = m_commands.front();
    if (ev.kind == StreamEvent::Kind::Nack) {
        if (c.failed) {
            m_commandTimer.stop();
            Command done = std::move(c);
            m_commands.pop_front();
            m_inFlight = false;
            m_decoder.setAckHint(StreamDecoder::AckHint::BareAck);
            done.failed(QStringLiteral("the Shimmer refused %1 (NACK)").arg(done.name));
            sendNext();
            return;
        }
        fail(QStringLiteral("Shimmer refused %1 (NACK); is it still streaming?").arg(c.name));
        return;
    }
    const bool match = (c.reply == 0 && ev.kind == StreamEvent::Kind::Ack) ||
                       (ev.kind == StreamEvent::Kind::Response && ev.opcode == c.reply) ||
                       (c.reply == op::kInstream && ev.kind == StreamEvent::Kind::Instream);
    if (!match) return;
    m_commandTimer.stop();
    Command done = std::move(c);
    m_commands.pop_front();
    m_inFlight = false;
    m_completedSentS = done.attempts == 1 ? done.sentAtS : std::numeric_limits<double>::quiet_NaN();
    // With nothing in flight an FF is a bare ACK: a stray FF in garbage must not
    // swallow the following packets as a "reply".
    m_decoder.setAckHint(StreamDecoder::AckHint::BareAck);
    if (done.done) done.done(ev);
    sendNext();
}

void ShimmerDriver::buildSequence() {
    // §5: stop first (harmless; a stream left running would confuse the replies).
    queue({{op::kStopStreaming}, 0, QStringLiteral("STOP_STREAMING"), true, nullptr, 0});
    queue({{op::kGetHwVersion}, op::kHwVersionRsp, QStringLiteral("GET_DEVICE_VERSION"), false,
           [this](const StreamEvent& ev) {
               m_hardwareVersion = ev.payload.empty() ? 0 : ev.payload[0];
               if (m_hardwareVersion != 3) {
                   fail(QStringLiteral("expected a Shimmer3 (hardware version 3), got %1").arg(m_hardwareVersion));
               }
           },
           0});
    queue({{op::kGetFwVersion}, op::kFwVersionRsp, QStringLiteral("GET_FW_VERSION"), false,
           [this](const StreamEvent& ev) {
               m_firmware = parseFirmwareVersion(ev.payload);
               m_decoder.setTimestampBytes(m_firmware.timestampBytes());
               if (m_firmware.supportsBoardId()) {
                   queue({{op::kGetDaughterCardId, 0x03, 0x00}, op::kDaughterCardIdRsp, QStringLiteral("GET_DAUGHTER_CARD_ID"), false,
                          [this](const StreamEvent& rsp) {
                              if (rsp.payload.size() >= 4) m_generation = generationFromBoard(rsp.payload[1], rsp.payload[2], rsp.payload[3]);
                          },
                          0});
               } else {
                   m_generation = Generation::Gen1;
               }
               if (m_firmware.supportsAckPrefixSwitch()) {
                   queue({{op::kSetAckPrefix, 0x00}, 0, QStringLiteral("SET_INSTREAM_RESPONSE_ACK_PREFIX"), false, nullptr, 0});
               }
               if (m_config.crcBytes > 0 && m_firmware.supportsCrc()) {
                   queue({{op::kSetCrc, static_cast<std::uint8_t>(std::min(m_config.crcBytes, 2))}, 0, QStringLiteral("SET_CRC"), false,
                          nullptr, 0});
               }
               const std::uint16_t divider = dividerForRate(m_config.samplingRateHz);
               queue({{op::kSetSamplingRate, static_cast<std::uint8_t>(divider & 0xFF), static_cast<std::uint8_t>(divider >> 8)}, 0,
                      QStringLiteral("SET_SAMPLING_RATE"), false, nullptr, 0});
               const std::uint32_t sensors = sensorsForRole(m_config.role);
               queue({{op::kSetSensors, static_cast<std::uint8_t>(sensors & 0xFF), static_cast<std::uint8_t>((sensors >> 8) & 0xFF),
                       static_cast<std::uint8_t>(sensors >> 16)},
                      0, QStringLiteral("SET_SENSORS"), false, nullptr, 0});
               queue({{op::kGetConfigBytes}, op::kConfigBytesRsp, QStringLiteral("GET_CONFIG_SETUP_BYTES"), false,
                      [this](const StreamEvent& rsp) {
                          std::copy_n(rsp.payload.begin(), 4, m_configBytes.begin());
                          m_configBytes[2] = static_cast<std::uint8_t>((m_configBytes[2] & ~0x03) | (m_config.gyroRangeCode & 0x03));
                          if (m_generation == Generation::Gen1) {
                              m_configBytes[2] = static_cast<std::uint8_t>((m_configBytes[2] & 0x1F) | ((m_config.magRangeCode & 0x07) << 5));
                          }
                          // Ranges change the stored calibration the device returns (§4.2),
                          // so calibration is read after this.
                          m_commands.push_front({{op::kSetConfigBytes, m_configBytes[0], m_configBytes[1], m_configBytes[2], m_configBytes[3]},
                                                 0, QStringLiteral("SET_CONFIG_SETUP_BYTES"), false, nullptr, 0});
                      },
                      0});
               queue({{op::kGetAllCalibration}, op::kAllCalibrationRsp, QStringLiteral("GET_ALL_CALIBRATION"), false,
                      [this](const StreamEvent& rsp) {
                          const Generation gen = m_generation == Generation::Unknown ? Generation::Gen1 : m_generation;
                          m_calibration = parseAllCalibration(rsp.payload, gen, m_configBytes);
                          m_calibrator = SampleCalibrator(m_calibration);
                      },
                      0});
               queue({{op::kInquiry}, op::kInquiryRsp, QStringLiteral("INQUIRY"), false,
                      [this](const StreamEvent&) {
                          m_inquiry = m_decoder.inquiry();
                          const std::uint32_t want = sensorsForRole(m_config.role);
                          if (!m_inquiry || !m_decoder.hasLayout()) {
                              fail(QStringLiteral("the inquiry reply could not be decoded"));
                              return;
                          }
                          const auto& l = m_decoder.layout();
                          const bool ok = (!(want & sensor::kLnAccel) || l.lnAccel[2] >= 0) && (!(want & sensor::kGyro) || l.gyro[2] >= 0) &&
                                          (!(want & sensor::kMag) || l.mag[2] >= 0);
                          if (!ok) fail(QStringLiteral("the Shimmer did not enable the sensors this role needs"));
                      },
                      0});
               if (m_config.streamOnConnect) {
                   queueStart();
               } else {
                   queue({{op::kTestConnection}, 0, QStringLiteral("TEST_CONNECTION"), false,
                          [this](const StreamEvent&) { setState(State::Connected); }, 0});
               }
           },
           0});
    m_decoder.setGeneration(m_generation);
}

void ShimmerDriver::queueStart() {
    queue({{op::kStartStreaming}, 0, QStringLiteral("START_STREAMING"), false,
           [this](const StreamEvent&) {
               const bool restored = m_everStreamed;
               m_everStreamed = true;
               m_retryAttempt = 0;
               if (restored) ++m_stats.reconnects;
               setState(State::Streaming);
               emit streamingStarted();
               if (restored) emit linkRestored();
               schedulePing();
           },
           0});
}

void ShimmerDriver::schedulePing() {
    if (m_config.clockPingMs > 0 && m_state == State::Streaming) m_pingTimer.start(m_config.clockPingMs);
}

void ShimmerDriver::sendPing() {
    if (m_state != State::Streaming || !m_io) return;
    if (!m_commands.empty() || m_ping.active) {  // others first; never two pings at once
        schedulePing();
        return;
    }
    const bool rwc = m_pingWithRwc;
    // A bare ACK is one byte: without CRC a stray FF could pass for it and make a
    // round trip look shorter than the link allows (the minimum would take it).
    if (!rwc && m_decoder.crcBytes() == 0) return;
    Command c{{rwc ? op::kGetRwc : op::kTestConnection}, static_cast<std::uint8_t>(rwc ? op::kRwcRsp : 0),
              rwc ? QStringLiteral("GET_RWC") : QStringLiteral("TEST_CONNECTION"), true,
              [this, rwc](const StreamEvent& ev) {
                  // The reply follows the packets sampled before the unit read the request;
                  // the next packet bounds it from above (bracketPing).
                  if (m_packetsThisLink > 0 && std::isfinite(m_completedSentS)) {
                      m_ping.active = true;
                      m_ping.sentS = m_completedSentS;
                      m_ping.prevTicks = m_lastGlobalTicks;
                      m_ping.haveRwc = rwc && ev.payload.size() == 8;
                      m_ping.rwc = 0;
                      for (std::size_t i = 0; m_ping.haveRwc && i < 8; ++i) m_ping.rwc |= static_cast<std::uint64_t>(ev.payload[i]) << (8 * i);
                  }
                  schedulePing();
              },
              0};
    c.maxAttempts = 1;
    c.failed = [this, rwc](const QString&) {
        if (rwc) m_pingWithRwc = false;  // a firmware without GET_RWC: the bare ACK still brackets
        schedulePing();
    };
    queue(std::move(c));
    sendNext();
}

void ShimmerDriver::bracketPing(std::uint64_t packetTicks) {
    const PendingPing p = m_ping;
    m_ping.active = false;
    if (!m_inquiry || packetTicks <= p.prevTicks || packetTicks - p.prevTicks != m_inquiry->divider) return;  // a loss: too wide
    // The unit read the request at a tick in [prev, next] of its packet clock.
    std::uint64_t hi = packetTicks;
    if (p.haveRwc) {
        const auto lo = static_cast<std::int64_t>(p.rwc) - static_cast<std::int64_t>(packetTicks);
        const auto up = static_cast<std::int64_t>(p.rwc) - static_cast<std::int64_t>(p.prevTicks);
        if (!m_haveRwcOffset) {
            m_rwcOffsetLo = lo;
            m_rwcOffsetHi = up;
            m_haveRwcOffset = true;
        } else {
            const std::int64_t nlo = std::max(m_rwcOffsetLo, lo), nhi = std::min(m_rwcOffsetHi, up);
            if (nlo > nhi + 1) {
                // Contradiction: this RWC does not count the packet clock (another
                // firmware), or the unit restarted. Learn again; give up after three.
                m_haveRwcOffset = false;
                if (++m_rwcContradictions >= 3) m_pingWithRwc = false;
            } else {
                m_rwcOffsetLo = nlo;
                m_rwcOffsetHi = std::max(nlo, nhi);
            }
        }
        if (m_haveRwcOffset) {
            const std::int64_t fromRwc = static_cast<std::int64_t>(p.rwc) - m_rwcOffsetLo;
            if (fromRwc < static_cast<std::int64_t>(p.prevTicks) - 1 || fromRwc > static_cast<std::int64_t>(hi) + 1) return;  // not this unit's answer
            hi = static_cast<std::uint64_t>(std::clamp<std::int64_t>(fromRwc, static_cast<std::int64_t>(p.prevTicks),
                                                                     static_cast<std::int64_t>(hi)));
        }
        m_stats.rwcClock = m_haveRwcOffset && m_rwcOffsetHi - m_rwcOffsetLo < static_cast<std::int64_t>(m_inquiry->divider) / 4;
    }
    m_aligner.observeRoundTrip(p.sentS, static_cast<double>(hi) / kClockHz);
    ++m_stats.roundTrips;
    m_stats.oneWayLatencyMs = m_aligner.oneWayLatencyS() * 1e3;
}

bool ShimmerDriver::startStreaming() {
    if (m_state != State::Connected || !m_io) return false;
    queueStart();
    sendNext();
    return true;
}

bool ShimmerDriver::blinkLed(int toggles, int intervalMs) {
    const bool up = m_io && (m_state == State::Connected || m_state == State::Configuring || m_state == State::Streaming);
    if (!up || blinking() || toggles <= 0) return false;
    m_blinkTotal = toggles;
    m_blinkLeft = toggles;
    m_blinkIntervalMs = std::max(20, intervalMs);
    sendLedToggle();
    return true;
}

void ShimmerDriver::sendLedToggle() {
    if (m_blinkLeft <= 0 || !m_io) return;
    --m_blinkLeft;
    m_blinkInFlight = true;
    Command c{{op::kToggleLed}, 0, QStringLiteral("TOGGLE_LED"), true,
              [this](const StreamEvent&) {
                  m_blinkInFlight = false;
                  ++m_ledAcks;
                  const int done = m_blinkTotal - m_blinkLeft;
                  emit ledToggled(done, m_blinkTotal);
                  if (m_blinkLeft > 0) {
                      m_blinkTimer.start(m_blinkIntervalMs);
                  } else {
                      endBlink(true, {});
                  }
              },
              0};
    c.maxAttempts = 1;
    c.failed = [this](const QString& why) { endBlink(false, why); };
    queue(std::move(c));
    sendNext();
}

void ShimmerDriver::endBlink(bool ok, const QString& message) {
    m_blinkTimer.stop();
    m_blinkLeft = 0;
    m_blinkInFlight = false;
    emit ledBlinkFinished(ok, message);
}

void ShimmerDriver::requestBattery() {
    queue({{op::kGetVbatt}, op::kInstream, QStringLiteral("GET_VBATT"), true, nullptr, 0});
    sendNext();
}

void ShimmerDriver::startCapture(const QString& path) {
    m_capture = std::make_unique<CaptureWriter>(path.toStdString());
    m_captureClock.start();
}

void ShimmerDriver::stopCapture() {
    if (m_capture) m_capture->flush();
    m_capture.reset();
}

void ShimmerDriver::onReadyRead() {
    if (!m_io) return;
    const QByteArray data = m_io->readAll();
    if (data.isEmpty()) return;
    const double arrival = nowS();
    m_bytesRead += static_cast<std::uint64_t>(data.size());
    const auto bytes = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(data.constData()),
                                                     static_cast<std::size_t>(data.size()));
    if (m_capture) m_capture->write(CaptureRecord::Direction::DeviceToHost, static_cast<std::uint64_t>(m_captureClock.nsecsElapsed()), bytes);
    m_decoder.setGeneration(m_generation);
    m_events.clear();
    m_decoder.feed(bytes, m_events);
    // handle() may close the link (fail); stop when the decoder was replaced.
    for (std::size_t i = 0; i < m_events.size() && m_io; ++i) handle(m_events[i], arrival);
    m_stats.skippedBytes = m_decoderBase.skippedBytes + m_decoder.stats().skippedBytes;
    m_stats.crcErrors = m_decoderBase.crcErrors + m_decoder.stats().crcErrors;
    emit statsChanged();
}

void ShimmerDriver::handle(const StreamEvent& ev, double arrivalS) {
    switch (ev.kind) {
    case StreamEvent::Kind::Packet: {
        // Packets while START_STREAMING is in flight mean its ACK was lost on the
        // way: the device is streaming, so take the packet as the acknowledgement.
        if ((m_state == State::Configuring || m_state == State::Connected) && m_inFlight && !m_commands.empty() &&
            m_commands.front().bytes == std::vector<std::uint8_t>{op::kStartStreaming}) {
            completeCommand(StreamEvent{});
        }
        if (!m_inquiry || m_state != State::Streaming) return;  // trailing packets of an earlier stream
        const std::uint64_t modulus = m_decoder.layout().timestampBytes == 2 ? (1u << 16) : (1u << 24);
        std::uint64_t lost = ev.lostBefore;
        if (!m_haveGlobal) {
            m_tickBase = 0;
            m_haveGlobal = true;
            m_rebase = false;
        } else if (m_rebase) {
            // A new connection: the device RTC kept running, so the gap is real time.
            const std::uint64_t delta = (ev.sample.timestamp + modulus - m_lastRawTs) % modulus;
            const std::uint64_t global = m_lastGlobalTicks + delta;
            m_tickBase = static_cast<std::int64_t>(global) - static_cast<std::int64_t>(ev.ticks);
            const std::uint16_t divider = m_inquiry->divider;
            const std::uint64_t periods = (delta + divider / 2) / divider;
            lost = periods > 0 ? periods - 1 : 0;
            m_rebase = false;
        }
        const auto global = static_cast<std::uint64_t>(static_cast<std::int64_t>(ev.ticks) + m_tickBase);
        m_lastGlobalTicks = global;
        m_lastRawTs = ev.sample.timestamp;
        ++m_packetsThisLink;
        if (m_ping.active) bracketPing(global);
        ShimmerSample s;
        m_calibrator.apply(ev.sample, s.value);
        s.value.ticks = global;
        s.value.deviceTimeS = static_cast<double>(global) / kClockHz;
        m_aligner.observe(s.value.deviceTimeS, arrivalS);
        // A refit of the alignment may move the mapping back a little; the streams
        // of a session must stay strictly increasing, so never step backwards.
        s.sessionTimeS = std::max(m_aligner.toSession(s.value.deviceTimeS), m_lastSessionS + 1e-6);
        m_lastSessionS = s.sessionTimeS;
        s.arrivalTimeS = arrivalS;
        s.lostBefore = lost;
        ++m_stats.packets;
        m_stats.lostPackets += lost;
        m_stats.excessLatencyMs += 0.05 * (m_aligner.lastExcessDelayS() * 1e3 - m_stats.excessLatencyMs);
        if (m_sink) m_sink(s);
        emit sampleReady(s);
        return;
    }
    case StreamEvent::Kind::Instream:
        if (ev.opcode == op::kInstreamBattery && ev.payload.size() == 3) {
            const int raw = ev.payload[0] | (ev.payload[1] << 8);
            m_batteryMilliVolt = raw * 3000.0 / 4095.0 * 2.0;
            emit batteryChanged(m_batteryMilliVolt, ev.payload[2]);
        }
        completeCommand(ev);
        return;
    case StreamEvent::Kind::Ack:
    case StreamEvent::Kind::Nack:
    case StreamEvent::Kind::Response: completeCommand(ev); return;
    }
}

}  // namespace armrehab::devices
