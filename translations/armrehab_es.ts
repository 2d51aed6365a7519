<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
<context>
    <name>armrehab::ui</name>
    <message>
        <source>The display platform &quot;%1&quot; has no OpenGL.</source>
        <translation>La plataforma de visualización «%1» no tiene OpenGL.</translation>
    </message>
    <message>
        <source>No OpenGL context could be created.</source>
        <translation>No se pudo crear un contexto OpenGL.</translation>
    </message>
    <message>
        <source>The OpenGL context could not be made current.</source>
        <translation>No se pudo activar el contexto OpenGL.</translation>
    </message>
    <message>
        <source>OpenGL %1.%2 found; the 3D view needs 3.2 or later.</source>
        <translation>Se encontró OpenGL %1.%2; la vista 3D necesita la versión 3.2 o posterior.</translation>
    </message>
</context>
<context>
    <name>armrehab::ui::DeviceSessionPlayer</name>
    <message>
        <source>robot: %1</source>
        <translation>robot: %1</translation>
    </message>
    <message>
        <source>Recording stopped: %1</source>
        <translation>Grabación detenida: %1</translation>
    </message>
    <message>
        <source>Cannot record the session: %1</source>
        <translation>No se puede grabar la sesión: %1</translation>
    </message>
    <message>
        <source>%1 %2 % lost</source>
        <translation>%1 %2 % perdido</translation>
    </message>
    <message>
        <source>%1 connecting…</source>
        <translation>%1 conectando…</translation>
    </message>
    <message>
        <source>upper arm</source>
        <translation>brazo</translation>
    </message>
    <message>
        <source>shoulder</source>
        <translation>hombro</translation>
    </message>
    <message>
        <source>robot %1 % lost</source>
        <translation>robot %1 % perdido</translation>
    </message>
    <message>
        <source>robot connecting…</source>
        <translation>robot conectando…</translation>
    </message>
    <message>
        <source>recording %1 s</source>
        <translation>grabando %1 s</translation>
    </message>
    <message>
        <source>calibration: %1</source>
        <translation>calibración: %1</translation>
    </message>
    <message>
        <source>Live session · %1</source>
        <translation>Sesión en vivo · %1</translation>
    </message>
</context>
<context>
    <name>armrehab::ui::MainWindow</name>
    <message>
        <source>ArmRehab</source>
        <translation>ArmRehab</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Pacientes</translation>
    </message>
    <message>
        <source>Patient list</source>
        <translation>Lista de pacientes</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>Base de datos: %1</translation>
    </message>
    <message>
        <source>3D view: OpenGL %1.%2 (%3)</source>
        <translation>Vista 3D: OpenGL %1.%2 (%3)</translation>
    </message>
    <message>
        <source>3D view unavailable: %1</source>
        <translation>Vista 3D no disponible: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Reset 3D View</source>
        <translation>&amp;Restablecer vista 3D</translation>
    </message>
    <message>
        <source>&amp;Full Screen</source>
        <translation>&amp;Pantalla completa</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>&amp;About ArmRehab</source>
        <translation>&amp;Acerca de ArmRehab</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Acerca de &amp;Qt</translation>
    </message>
    <message>
        <source>About ArmRehab</source>
        <translation>Acerca de ArmRehab</translation>
    </message>
    <message>
        <source>&lt;h3&gt;ArmRehab %1&lt;/h3&gt;&lt;p&gt;Robot-aided upper-limb rehabilitation with live reconstruction of the arm from the robot&apos;s handle and two wearable sensors.&lt;/p&gt;&lt;p&gt;Database: %2&lt;/p&gt;</source>
        <translation>&lt;h3&gt;ArmRehab %1&lt;/h3&gt;&lt;p&gt;Rehabilitación de miembro superior asistida por robot, con reconstrucción en directo del brazo a partir del mango del robot y dos sensores portátiles.&lt;/p&gt;&lt;p&gt;Base de datos: %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Simulated patient: a sensor is missing</source>
        <translation>Paciente simulado: falta un sensor</translation>
    </message>
    <message>
        <source> — trunk compensation!</source>
        <translation> — ¡compensación con el tronco!</translation>
    </message>
    <message>
        <source>Live session: a sensor is missing</source>
        <translation>Sesión en vivo: falta un sensor</translation>
    </message>
    <message>
        <source>%8 · abduction %1° · flexion %2° · rotation %3° · elbow %4° · pronation %5° · shoulder moved %6 cm%7</source>
        <translation>%8 · abducción %1° · flexión %2° · rotación %3° · codo %4° · pronación %5° · hombro desplazado %6 cm%7</translation>
    </message>
    <message>
        <source>Live session</source>
        <translation>Sesión en vivo</translation>
    </message>
    <message>
        <source>Simulated patient</source>
        <translation>Paciente simulado</translation>
    </message>
</context>
<context>
    <name>armrehab::ui::SimulatedPatientPlayer</name>
    <message>
        <source>Simulated patient: preparing…</source>
        <translation>Paciente simulado: preparando…</translation>
    </message>
    <message>
        <source>Simulated patient unavailable: %1</source>
        <translation>Paciente simulado no disponible: %1</translation>
    </message>
</context>
<context>
    <name>armrehab::ui::View3DPanel</name>
    <message>
        <source>Drag to rotate, right-drag or wheel to zoom, middle-drag to pan. Press Home to reset the view.</source>
        <translation>Arrastre para girar; arrastre con el botón derecho o use la rueda para acercar; arrastre con el botón central para desplazar. Pulse Inicio para restablecer la vista.</translation>
    </message>
    <message>
        <source>&lt;b&gt;3D view unavailable&lt;/b&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;Joint angles, alerts and recording keep working; the 3D arm is shown when the application runs on a display with OpenGL 3.2 or later.</source>
        <translation>&lt;b&gt;Vista 3D no disponible&lt;/b&gt;&lt;br&gt;%1&lt;br&gt;&lt;br&gt;Los ángulos articulares, las alertas y la grabación siguen funcionando; el brazo en 3D se muestra cuando la aplicación se ejecuta en una pantalla con OpenGL 3.2 o posterior.</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Qt platform plug-in (xcb, wayland, offscreen).</source>
        <translation>Complemento de plataforma de Qt (xcb, wayland, offscreen).</translation>
    </message>
    <message>
        <source>SQLite database file (default: %1).</source>
        <translation>Archivo de base de datos SQLite (predeterminado: %1).</translation>
    </message>
    <message>
        <source>User-interface language: en or es.</source>
        <translation>Idioma de la interfaz: en o es.</translation>
    </message>
    <message>
        <source>Close the window after this many milliseconds.</source>
        <translation>Cerrar la ventana tras estos milisegundos.</translation>
    </message>
    <message>
        <source>Save a PNG of the window once it is shown, then quit.</source>
        <translation>Guardar un PNG de la ventana cuando se muestre y salir.</translation>
    </message>
    <message>
        <source>ArmRehab: robot-aided upper-limb rehabilitation with live arm reconstruction.</source>
        <translation>ArmRehab: rehabilitación de miembro superior asistida por robot con reconstrucción del brazo en directo.</translation>
    </message>
    <message>
        <source>PostgreSQL connection of a clinic server, e.g. &quot;host=db port=5432 dbname=armrehab user=ws1&quot; (default: $ARMREHAB_DB_PG, else the embedded SQLite file).</source>
        <translation>Conexión PostgreSQL a un servidor de la clínica, p. ej. &quot;host=db port=5432 dbname=armrehab user=ws1&quot; (predeterminado: $ARMREHAB_DB_PG; si no, el archivo SQLite integrado).</translation>
    </message>
    <message>
        <source>Delay before --screenshot, ms (default 500).</source>
        <translation>Espera antes de --screenshot, ms (predeterminado 500).</translation>
    </message>
    <message>
        <source>Upper-arm Shimmer3 of a live session: Bluetooth MAC or serial device.</source>
        <translation>Shimmer3 del brazo en una sesión en vivo: MAC Bluetooth o dispositivo serie.</translation>
    </message>
    <message>
        <source>Shoulder Shimmer3 (MARG) of a live session: Bluetooth MAC or serial device.</source>
        <translation>Shimmer3 del hombro (MARG) en una sesión en vivo: MAC Bluetooth o dispositivo serie.</translation>
    </message>
    <message>
        <source>Robot link of a live session, HOST[:PORT] (default port 47800).</source>
        <translation>Enlace con el robot en una sesión en vivo, HOST[:PUERTO] (puerto predeterminado 47800).</translation>
    </message>
    <message>
        <source>meta.json of a live session: subject, mounting, calibration timeline.</source>
        <translation>meta.json de una sesión en vivo: sujeto, montaje y cronología de calibración.</translation>
    </message>
</context>
</TS>
