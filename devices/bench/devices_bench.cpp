// SPDX-License-Identifier: GPL-3.0-or-later
// devices_bench: throughput of the Shimmer3 and robot parsers, and the
// end-to-end latency from a packet's bytes arriving on a pty to the sample
// reaching a consumer of ShimmerDriver (sink callback), and through the whole
// live path (DeviceManager → LiveDeviceSource → OnlineReconstructor input).
#include "core/reconstruction/session_reconstructor.h"
#include "devices/device_manager.h"
#include "devices/robot/robot_protocol.h"
#include "devices/sources/live_device_source.h"
#include "devices/shimmer/shimmer_driver.h"
#include "devices/shimmer/shimmer_emulator.h"

#include <QCoreApplication>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

using namespace armrehab::devices;

namespace {

std::vector<std::uint8_t> makeStream(int crcBytes, int packets) {
    shimmer::ShimmerEmulator emu;
    std::vector<std::uint8_t> cmd{0x05, 0x40, 0x01, 0x08, 0xE0, 0x20, 0x00, 0x8B, static_cast<std::uint8_t>(crcBytes), 0x07};
    emu.receive(cmd);
    return emu.advance(packets / 102.4);
}

void decodeStream(benchmark::State& state, int crcBytes) {
    const int packets = 10000;
    const auto stream = makeStream(crcBytes, packets);
    shimmer::InquiryInfo info;
    info.divider = 320;
    info.channels = shimmer::channelListForSensors(0x0020E0, shimmer::MagLayout::Dlhc);
    const auto layout = shimmer::makeLayout(info, 3, shimmer::MagLayout::Dlhc);
    std::vector<shimmer::StreamEvent> events;
    events.reserve(static_cast<std::size_t>(packets) + 10);
    std::size_t decoded = 0;
    for (auto _ : state) {
        shimmer::StreamDecoder d;
        d.setLayout(layout, 320);
        d.setCrcBytes(crcBytes);
        events.clear();
        for (std::size_t i = 0; i < stream.size(); i += 256) {
            d.feed(std::span(stream).subspan(i, std::min<std::size_t>(256, stream.size() - i)), events);
        }
        decoded = events.size();
        benchmark::DoNotOptimize(events.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(decoded));
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
}

void BM_ShimmerDecode(benchmark::State& state) { decodeStream(state, 0); }
void BM_ShimmerDecodeCrc2(benchmark::State& state) { decodeStream(state, 2); }
BENCHMARK(BM_ShimmerDecode)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShimmerDecodeCrc2)->Unit(benchmark::kMillisecond);

void BM_RobotParse(benchmark::State& state) {
    robot::PosePayload p;
    p.p_r_ee = {0.1, 0.4, 0.1};
    p.q_r_ee = {1, 0, 0, 0};
    p.forceN = std::array<float, 3>{1, 2, 3};
    const auto bytes = robot::serializeMessage(robot::Message{1, p});
    for (auto _ : state) benchmark::DoNotOptimize(robot::parseMessage(bytes));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_RobotParse);

/// The device side of the latency benches: an emulator serving a pty whose
/// slave the host opens like /dev/rfcomm0.
struct PtyDevice {
    int master = -1;
    int slave = -1;
    char name[256] = {};
    shimmer::ShimmerEmulator emu;
    double t = 0.0;

    bool open() {
        if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) return false;
        termios tio{};
        ::tcgetattr(slave, &tio);
        ::cfmakeraw(&tio);
        ::tcsetattr(slave, TCSANOW, &tio);
        ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
        return true;
    }
    void serveCommands() {
        std::uint8_t buf[256];
        const ssize_t n = ::read(master, buf, sizeof buf);
        if (n > 0) {
            const auto reply = emu.receive(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
            if (!reply.empty() && ::write(master, reply.data(), reply.size()) < 0) return;
        }
    }
    /// Writes the next packet (one 102.4 Hz period later); false on a write error.
    bool writePacket() {
        t += 1.0 / 102.4;
        const auto bytes = emu.advance(t);  // exactly one packet
        return ::write(master, bytes.data(), bytes.size()) >= 0;
    }
    ~PtyDevice() {
        if (master >= 0) ::close(master);
        if (slave >= 0) ::close(slave);
    }
};

/// Runs the measurement once the host streams: `delivered` counts samples at
/// the consumer being measured. Packets go out at the real 102.4 Hz spacing
/// budget: if one is not delivered within a period (the decoder waits for the
/// next packet in the rare case that the packet's last bytes look like the start
/// of its successor), the next packet is written, exactly as the device would,
/// and the wait counts as latency.
void measureLatency(benchmark::State& state, PtyDevice& dev, const std::uint64_t& delivered) {
    // Warm-up: the first packet of a stream is confirmed by the next one (out of
    // lock); from then on each packet is delivered as soon as its last byte arrives.
    for (int i = 0; i < 3; ++i) dev.writePacket();
    const auto warm = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (delivered == 0 && std::chrono::steady_clock::now() < warm) QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    for (int i = 0; i < 50; ++i) QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    const std::uint64_t base = delivered;
    std::uint64_t written = 0, delayed = 0;
    for (auto _ : state) {
        ++written;
        const auto start = std::chrono::steady_clock::now();
        if (!dev.writePacket()) break;
        const auto period = start + std::chrono::microseconds(9766);
        while (delivered - base < written && std::chrono::steady_clock::now() < period) {
            QCoreApplication::processEvents(QEventLoop::AllEvents);
        }
        const auto end = std::chrono::steady_clock::now();
        if (delivered - base < written) ++delayed;
        state.SetIterationTime(std::chrono::duration<double>(end - start).count());
    }
    state.counters["delayed_fraction"] = static_cast<double>(delayed) / static_cast<double>(std::max<std::uint64_t>(1, written));
}

template <typename IsStreaming>
bool waitStreaming(PtyDevice& dev, IsStreaming streaming) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!streaming() && std::chrono::steady_clock::now() < deadline) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        dev.serveCommands();
    }
    return streaming();
}

/// Packet bytes on the pty → calibrated sample at the driver's sink callback.
void BM_PtyToSampleLatency(benchmark::State& state) {
    PtyDevice dev;
    if (!dev.open()) {
        state.SkipWithError("openpty failed");
        return;
    }
    ShimmerConfig config;
    config.crcBytes = static_cast<int>(state.range(0));
    ShimmerDriver driver(config);
    std::uint64_t delivered = 0;
    driver.setSampleSink([&](const ShimmerSample&) { ++delivered; });
    driver.connectSerial(QString::fromLocal8Bit(dev.name));
    if (!waitStreaming(dev, [&] { return driver.state() == ShimmerDriver::State::Streaming; })) {
        state.SkipWithError("driver did not start streaming");
        return;
    }
    measureLatency(state, dev, delivered);
    driver.disconnectDevice();
}
BENCHMARK(BM_PtyToSampleLatency)->Arg(0)->Arg(2)->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(3000);

/// The application's whole live path: packet bytes on the pty → DeviceManager →
/// LiveDeviceSource (session clock, contract sample) → in the OnlineReconstructor's
/// input buffer, i.e. available to the reconstruction.
void BM_PtyToReconstructionInputLatency(benchmark::State& state) {
    PtyDevice dev;
    if (!dev.open()) {
        state.SkipWithError("openpty failed");
        return;
    }
    DeviceManager manager;
    ShimmerConfig config;
    config.crcBytes = 2;
    manager.assign(ShimmerRole::Shoulder, QString::fromLocal8Bit(dev.name), config);
    LiveDeviceSource source(manager);
    armrehab::core::OnlineReconstructor online{armrehab::core::SessionMeta{}};
    std::uint64_t delivered = 0;
    QObject::connect(&source, &SampleSource::shoulderMargSample, [&](const armrehab::core::MargSample& s) {
        online.addShoulderMarg(s);
        ++delivered;
    });
    source.start();
    if (!waitStreaming(dev, [&] { return manager.quality(ShimmerRole::Shoulder).state == ShimmerDriver::State::Streaming; })) {
        state.SkipWithError("driver did not start streaming");
        return;
    }
    measureLatency(state, dev, delivered);
    source.stop();
}
BENCHMARK(BM_PtyToReconstructionInputLatency)->UseManualTime()->Unit(benchmark::kMicrosecond)->Iterations(3000);

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
