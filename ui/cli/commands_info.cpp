// SPDX-License-Identifier: GPL-3.0-or-later
// `info` and `devices`: what this installation is and what it can connect to.

#include "core/version.h"
#include "db/database.h"
#include "devices/link_inventory.h"
#include "ui/app_environment.h"
#include "ui/cli/command.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

namespace armrehab::cli {
namespace {

const QCommandLineOption kJson(QStringLiteral("json"), QStringLiteral("Print JSON."));

OptionTable jsonTable() { return {{kJson}}; }

int runInfo(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const QCommandLineOption& json = kJson;
    jsonTable().addTo(parser);
    parseOrThrow(parser, QStringLiteral("info"), args, 0, 0);
    const QJsonObject info{
        {QStringLiteral("version"), QString::fromLatin1(core::versionString())},
        {QStringLiteral("qt"), QString::fromLatin1(qVersion())},
        {QStringLiteral("data_dir"), QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)},
        {QStringLiteral("database"), db::defaultSqlitePath()},
        {QStringLiteral("log_dir"), ui::logDirectory()},
    };
    if (parser.isSet(json)) {
        io.out << QJsonDocument(info).toJson(QJsonDocument::Indented);
    } else {
        for (auto it = info.begin(); it != info.end(); ++it) {
            io.out << it.key().leftJustified(10) << ' ' << it.value().toString() << '\n';
        }
    }
    return 0;
}

int runDevices(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const QCommandLineOption& json = kJson;
    jsonTable().addTo(parser);
    parseOrThrow(parser, QStringLiteral("devices"), args, 0, 0);
    const auto bt = devices::queryBluetoothAdapter();
    const auto ports = devices::listSerialPorts();
    if (parser.isSet(json)) {
        QJsonArray portList;
        for (const auto& p : ports) {
            portList.append(QJsonObject{{QStringLiteral("path"), p.systemLocation},
                                        {QStringLiteral("description"), p.description},
                                        {QStringLiteral("rfcomm"), p.isBluetoothRfcomm}});
        }
        const QJsonObject doc{{QStringLiteral("bluetooth"),
                               QJsonObject{{QStringLiteral("present"), bt.present},
                                           {QStringLiteral("powered"), bt.poweredOn},
                                           {QStringLiteral("address"), bt.address},
                                           {QStringLiteral("name"), bt.name}}},
                              {QStringLiteral("serial_ports"), portList}};
        io.out << QJsonDocument(doc).toJson(QJsonDocument::Indented);
        return 0;
    }
    if (!bt.present) {
        io.out << "Bluetooth: no adapter found (sensors can still be used through a bound /dev/rfcommN)\n";
    } else {
        io.out << "Bluetooth: " << bt.name << " " << bt.address << (bt.poweredOn ? " (on)" : " (off)") << '\n';
    }
    if (ports.isEmpty()) io.out << "Serial ports: none\n";
    for (const auto& p : ports) {
        io.out << "Serial port: " << p.systemLocation << (p.isBluetoothRfcomm ? " [RFCOMM]" : "") << ' '
               << p.description << '\n';
    }
    return 0;
}

}  // namespace

std::vector<Command> infoCommands() {
    return {
        {QStringLiteral("info"), QStringLiteral("[--json]"),
         QStringLiteral("Version, data folder, database and log locations."), runInfo, false, jsonTable},
        {QStringLiteral("devices"), QStringLiteral("[--json]"),
         QStringLiteral("Bluetooth adapter and serial ports available for sensors."), runDevices, false, jsonTable},
    };
}

}  // namespace armrehab::cli
