// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/link_inventory.h"

#include <QBluetoothLocalDevice>
#include <QSerialPortInfo>

namespace armrehab::devices {

QList<SerialPortEntry> listSerialPorts() {
    QList<SerialPortEntry> ports;
    const auto infos = QSerialPortInfo::availablePorts();
    ports.reserve(infos.size());
    for (const QSerialPortInfo& info : infos) {
        SerialPortEntry entry;
        entry.systemLocation = info.systemLocation();
        entry.description = info.description();
        entry.isBluetoothRfcomm = info.portName().startsWith(QLatin1String("rfcomm"));
        ports.push_back(entry);
    }
    return ports;
}

BluetoothAdapterState queryBluetoothAdapter() {
    BluetoothAdapterState state;
    // allDevices() asks BlueZ over D-Bus and returns an empty list at once when
    // there is no adapter or no bluetoothd, so this never hangs.
    const auto adapters = QBluetoothLocalDevice::allDevices();
    if (adapters.isEmpty()) return state;
    const QBluetoothLocalDevice local(adapters.first().address());
    state.present = local.isValid();
    state.poweredOn = state.present && local.hostMode() != QBluetoothLocalDevice::HostPoweredOff;
    state.address = adapters.first().address().toString();
    state.name = adapters.first().name();
    return state;
}

}  // namespace armrehab::devices
