<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>armrehab::ui</name>
    <message>
        <source>The display platform &quot;%1&quot; has no OpenGL.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No OpenGL context could be created.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The OpenGL context could not be made current.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenGL %1.%2 found; the 3D view needs 3.2 or later.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::DeviceSessionPlayer</name>
    <message>
        <source>robot: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot record the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 % lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shoulder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot %1 % lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibration: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live session · %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::MainWindow</name>
    <message>
        <source>ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D view: OpenGL %1.%2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D view unavailable: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset 3D View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Full Screen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;ArmRehab %1&lt;/h3&gt;&lt;p&gt;Robot-aided upper-limb rehabilitation with live reconstruction of the arm from the robot&apos;s handle and two wearable sensors.&lt;/p&gt;&lt;p&gt;Database: %2&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated patient: a sensor is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — trunk compensation!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live session: a sensor is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%8 · abduction %1° · flexion %2° · rotation %3° · elbow %4° · pronation %5° · shoulder moved %6 cm%7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated patient</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::SimulatedPatientPlayer</name>
    <message>
        <source>Simulated patient: preparing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated patient unavailable: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::View3DPanel</name>
    <message>
        <source>Drag to rotate, right-drag or wheel to zoom, middle-drag to pan. Press Home to reset the view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;3D view unavailable&lt;/b&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;Joint angles, alerts and recording keep working; the 3D arm is shown when the application runs on a display with OpenGL 3.2 or later.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Qt platform plug-in (xcb, wayland, offscreen).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SQLite database file (default: %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User-interface language: en or es.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the window after this many milliseconds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save a PNG of the window once it is shown, then quit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ArmRehab: robot-aided upper-limb rehabilitation with live arm reconstruction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PostgreSQL connection of a clinic server, e.g. &quot;host=db port=5432 dbname=armrehab user=ws1&quot; (default: $ARMREHAB_DB_PG, else the embedded SQLite file).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delay before --screenshot, ms (default 500).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper-arm Shimmer3 of a live session: Bluetooth MAC or serial device.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder Shimmer3 (MARG) of a live session: Bluetooth MAC or serial device.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot link of a live session, HOST[:PORT] (default port 47800).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>meta.json of a live session: subject, mounting, calibration timeline.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
