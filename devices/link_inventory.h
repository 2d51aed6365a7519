// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the machine offers for connecting sensors and the robot: serial ports
// (including bound RFCOMM devices such as /dev/rfcomm0) and the local
// Bluetooth adapter. Used by the pairing UI and `armrehab-cli` diagnostics.

#include <QList>
#include <QString>

namespace armrehab::devices {

/// One serial device node as the OS reports it.
struct SerialPortEntry {
    QString systemLocation;  ///< e.g. "/dev/rfcomm0", "/dev/ttyUSB0"
    QString description;     ///< driver/product text, may be empty
    bool isBluetoothRfcomm = false;  ///< true for /dev/rfcommN bindings
};

/// State of the local Bluetooth adapter.
struct BluetoothAdapterState {
    bool present = false;   ///< an adapter exists (BlueZ answered)
    bool poweredOn = false; ///< it is powered and can discover
    QString address;        ///< "AA:BB:CC:DD:EE:FF" when present
    QString name;           ///< adapter name when present
};

/// Lists serial ports. Never blocks on hardware; returns an empty list when none.
QList<SerialPortEntry> listSerialPorts();

/// Queries the default Bluetooth adapter. Without BlueZ/adapter returns
/// `present == false` immediately instead of waiting for a timeout.
BluetoothAdapterState queryBluetoothAdapter();

}  // namespace armrehab::devices
