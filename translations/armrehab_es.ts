<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
    <context>
        <name>armrehab::ui</name>
        <message>
            <source>The display platform "%1" has no OpenGL.</source>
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
        <name>armrehab::ui::AccountForm</name>
        <message>
            <source>e.g. mgarcia</source>
            <translation>p. ej. mgarcia</translation>
        </message>
        <message>
            <source>&amp;User name:</source>
            <translation>&amp;Usuario:</translation>
        </message>
        <message>
            <source>&amp;Full name:</source>
            <translation>&amp;Nombre completo:</translation>
        </message>
        <message>
            <source>&amp;Password:</source>
            <translation>&amp;Contraseña:</translation>
        </message>
        <message>
            <source>&amp;Repeat password:</source>
            <translation>&amp;Repetir contraseña:</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::AccountsController</name>
        <message>
            <source>Log &amp;out</source>
            <translation>Cerrar &amp;sesión</translation>
        </message>
        <message>
            <source>&amp;Lock screen</source>
            <translation>&amp;Bloquear pantalla</translation>
        </message>
        <message>
            <source>&amp;Accounts…</source>
            <translation>&amp;Cuentas…</translation>
        </message>
        <message>
            <source>End your session; the next user logs in</source>
            <translation>Termina su sesión; el siguiente usuario inicia la suya</translation>
        </message>
        <message>
            <source>Hide patient data until you enter your password again</source>
            <translation>Oculta los datos de pacientes hasta que vuelva a introducir su contraseña</translation>
        </message>
        <message>
            <source>Create therapist accounts, reset passwords, deactivate accounts</source>
            <translation>Crear cuentas de terapeutas, restablecer contraseñas, desactivar cuentas</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::AccountsLogic</name>
        <message>
            <source>At least %1 characters, not containing the user name.</source>
            <translation>Al menos %1 caracteres, sin incluir el nombre de usuario.</translation>
        </message>
        <message>
            <source>Too short: %1 of at least %2 characters.</source>
            <translation>Demasiado corta: %1 de al menos %2 caracteres.</translation>
        </message>
        <message>
            <source>The password must not contain the user name.</source>
            <translation>La contraseña no debe contener el nombre de usuario.</translation>
        </message>
        <message>
            <source>The two passwords differ.</source>
            <translation>Las dos contraseñas no coinciden.</translation>
        </message>
        <message>
            <source>Enter a user name.</source>
            <translation>Introduzca un nombre de usuario.</translation>
        </message>
        <message>
            <source>A user name has no spaces.</source>
            <translation>El nombre de usuario no lleva espacios.</translation>
        </message>
        <message>
            <source>Enter the person's full name.</source>
            <translation>Introduzca el nombre completo de la persona.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::AppSettings</name>
        <message>
            <source>Choose English or Spanish.</source>
            <translation>Elija inglés o español.</translation>
        </message>
        <message>
            <source>Enter a caution level between %1 and %2 cm.</source>
            <translation>Introduzca un nivel de precaución entre %1 y %2 cm.</translation>
        </message>
        <message>
            <source>Enter an alert level between %1 and %2 cm.</source>
            <translation>Introduzca un nivel de alerta entre %1 y %2 cm.</translation>
        </message>
        <message>
            <source>The alert level must be above the caution level (%1 cm).</source>
            <translation>El nivel de alerta debe superar el de precaución (%1 cm).</translation>
        </message>
        <message>
            <source>Enter a share of the movement between %1 and %2 %.</source>
            <translation>Introduzca una parte del movimiento entre el %1 y el %2 %.</translation>
        </message>
        <message>
            <source>Enter between %1 and %2 minutes.</source>
            <translation>Introduzca entre %1 y %2 minutos.</translation>
        </message>
        <message>
            <source>Choose where the game is shown.</source>
            <translation>Elija dónde se muestra el juego.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::CompensationBanner</name>
        <message>
            <source>ALERT: trunk compensation</source>
            <translation>ALERTA: compensación de tronco</translation>
        </message>
        <message>
            <source>CAUTION: trunk moving</source>
            <translation>PRECAUCIÓN: el tronco se mueve</translation>
        </message>
        <message>
            <source>Trunk position OK</source>
            <translation>Posición del tronco correcta</translation>
        </message>
        <message>
            <source>Shoulder %1 cm from its start position (alert level %2 cm). Ask the patient to sit back and keep the trunk still.</source>
            <translation>Hombro a %1 cm de su posición inicial (nivel de alerta %2 cm). Pida al paciente que apoye la espalda y mantenga el tronco quieto.</translation>
        </message>
        <message>
            <source>Shoulder %1 cm from its start position (caution level %2 cm, therapist-set, not evidence-based for stroke).</source>
            <translation>Hombro a %1 cm de su posición inicial (nivel de precaución %2 cm, fijado por el terapeuta, sin evidencia en ictus).</translation>
        </message>
        <message>
            <source>Shoulder within %1 cm of its start position.</source>
            <translation>Hombro a menos de %1 cm de su posición inicial.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::CompensationLevels</name>
        <message>
            <source>The patient's compensation levels (caution %1 cm, alert %2 cm) do not fit the workstation's; using the workstation's caution %3 cm and alert %4 cm.</source>
            <translation>Los niveles de compensación del paciente (precaución %1 cm, alerta %2 cm) no encajan con los del puesto; se usan los del puesto: precaución %3 cm y alerta %4 cm.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::CompensationMapWidget</name>
        <message>
            <source>Target %1</source>
            <translation>Objetivo %1</translation>
        </message>
        <message>
            <source>Compensation map</source>
            <translation>Mapa de compensaciones</translation>
        </message>
        <message>
            <source>target %1: alerts %2, cautions %3</source>
            <translation>objetivo %1: alertas %2, precauciones %3</translation>
        </message>
        <message>
            <source>No compensation events</source>
            <translation>Sin episodios de compensación</translation>
        </message>
        <message>
            <source>Compensation events per target direction</source>
            <translation>Episodios de compensación por dirección del objetivo</translation>
        </message>
        <message>
            <source>No compensation events in this trial.</source>
            <translation>No ha habido episodios de compensación en este ensayo.</translation>
        </message>
        <message>
            <source>Alerts: %1 · Cautions: %2 · darker = more events</source>
            <translation>Alertas: %1 · Precauciones: %2 · más oscuro = más episodios</translation>
        </message>
        <message>
            <source>%1 without a target.</source>
            <translation>%1 sin objetivo.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::DeviceSessionPlayer</name>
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
        <message>
            <source>Cannot open %1</source>
            <translation>No se puede abrir %1</translation>
        </message>
        <message>
            <source>robot</source>
            <translation>robot</translation>
        </message>
        <message>
            <source>%1 reconnecting…</source>
            <translation>%1 reconectando…</translation>
        </message>
        <message>
            <source>%1 failed</source>
            <translation>%1 con fallo</translation>
        </message>
        <message>
            <source>recording paused</source>
            <translation>grabación en pausa</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::DisplacementChart</name>
        <message>
            <source>Shoulder displacement from the reference position (cm)</source>
            <translation>Desplazamiento del hombro respecto a la posición de referencia (cm)</translation>
        </message>
        <message>
            <source>Time (s)</source>
            <translation>Tiempo (s)</translation>
        </message>
        <message>
            <source>cm</source>
            <translation>cm</translation>
        </message>
        <message>
            <source>Shoulder displacement</source>
            <translation>Desplazamiento del hombro</translation>
        </message>
        <message>
            <source>Caution %1 cm</source>
            <translation>Precaución %1 cm</translation>
        </message>
        <message>
            <source>Alert %1 cm</source>
            <translation>Alerta %1 cm</translation>
        </message>
        <message>
            <source>No data yet: the displacement appears once the arm is calibrated and the trial runs.</source>
            <translation>Aún no hay datos: el desplazamiento aparece cuando el brazo está calibrado y el ensayo en marcha.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::ExportDialog</name>
        <message>
            <source>Export for research</source>
            <translation>Exportar para investigación</translation>
        </message>
        <message>
            <source>&amp;Format:</source>
            <translation>&amp;Formato:</translation>
        </message>
        <message>
            <source>&amp;Save to:</source>
            <translation>&amp;Guardar en:</translation>
        </message>
        <message>
            <source>&amp;Browse…</source>
            <translation>E&amp;xaminar…</translation>
        </message>
        <message>
            <source>&amp;Pseudonymise (no name, record number or date of birth)</source>
            <translation>&amp;Seudonimizar (sin nombre, número de historia ni fecha de nacimiento)</translation>
        </message>
        <message>
            <source>Pseudo&amp;nym:</source>
            <translation>Seu&amp;dónimo:</translation>
        </message>
        <message>
            <source>random if left empty</source>
            <translation>aleatorio si se deja vacío</translation>
        </message>
        <message>
            <source>F&amp;rom</source>
            <translation>&amp;Desde</translation>
        </message>
        <message>
            <source>&amp;To</source>
            <translation>&amp;Hasta</translation>
        </message>
        <message>
            <source>&amp;Export</source>
            <translation>&amp;Exportar</translation>
        </message>
        <message>
            <source>Export into folder</source>
            <translation>Exportar a la carpeta</translation>
        </message>
        <message>
            <source>Export to file</source>
            <translation>Exportar al archivo</translation>
        </message>
        <message>
            <source>Exporting…</source>
            <translation>Exportando…</translation>
        </message>
        <message>
            <source>Cancel</source>
            <translation>Cancelar</translation>
        </message>
        <message numerus="yes">
            <source>Exported %n file(s) to %1.</source>
            <translation>
                <numerusform>Se exportaron %n archivo(s) a %1.</numerusform>
                <numerusform>Se exportaron %n archivo(s) a %1.</numerusform>
            </translation>
        </message>
        <message>
            <source>Left out: %1</source>
            <translation>No incluido: %1</translation>
        </message>
        <message>
            <source>The export failed: %1</source>
            <translation>La exportación falló: %1</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::ExportDialogLogic</name>
        <message>
            <source>Recorded session %1</source>
            <translation>Sesión grabada %1</translation>
        </message>
        <message>
            <source>Session of %1 %2 (%3)</source>
            <translation>Sesión de %1 %2 (%3)</translation>
        </message>
        <message>
            <source>All sessions of %1 %2 (record %3)</source>
            <translation>Todas las sesiones de %1 %2 (historia %3)</translation>
        </message>
        <message>
            <source>CSV tables (trials and movements)</source>
            <translation>Tablas CSV (ensayos y movimientos)</translation>
        </message>
        <message>
            <source>OpenSim joint angles (.mot)</source>
            <translation>Ángulos articulares para OpenSim (.mot)</translation>
        </message>
        <message>
            <source>OpenSense sensor orientations (.sto)</source>
            <translation>Orientaciones de los sensores para OpenSense (.sto)</translation>
        </message>
        <message>
            <source>OpenSim joint centres (.trc)</source>
            <translation>Centros articulares para OpenSim (.trc)</translation>
        </message>
        <message>
            <source>HL7 FHIR R4 bundle (.json)</source>
            <translation>Paquete HL7 FHIR R4 (.json)</translation>
        </message>
        <message>
            <source>Range of motion, durations and compensation per trial and per movement, for spreadsheets and statistics.</source>
            <translation>Rango de movimiento, duraciones y compensación por ensayo y por movimiento, para hojas de cálculo y estadística.</translation>
        </message>
        <message>
            <source>Joint angles in degrees over time, named as in OpenSim's Rajagopal model. Needs the session's recording.</source>
            <translation>Ángulos articulares en grados a lo largo del tiempo, con los nombres del modelo Rajagopal de OpenSim. Necesita la grabación de la sesión.</translation>
        </message>
        <message>
            <source>Orientations of the shoulder and upper-arm sensors as quaternions, with a calibration file for OpenSense. Needs the session's recording.</source>
            <translation>Orientaciones de los sensores del hombro y del brazo como cuaterniones, con un archivo de calibración para OpenSense. Necesita la grabación de la sesión.</translation>
        </message>
        <message>
            <source>Shoulder, elbow and wrist centres in millimetres over time. Needs the session's recording.</source>
            <translation>Centros del hombro, el codo y la muñeca en milímetros a lo largo del tiempo. Necesita la grabación de la sesión.</translation>
        </message>
        <message>
            <source>Range-of-motion results as FHIR Observations (LOINC, degrees) for the electronic health record.</source>
            <translation>Resultados del rango de movimiento como observaciones FHIR (LOINC, grados) para la historia clínica electrónica.</translation>
        </message>
        <message>
            <source>Choose where to save the export.</source>
            <translation>Elija dónde guardar la exportación.</translation>
        </message>
        <message>
            <source>This session's recording is not available, so only CSV and FHIR can be exported.</source>
            <translation>La grabación de esta sesión no está disponible; solo se puede exportar en CSV y FHIR.</translation>
        </message>
        <message>
            <source>The first day of the period is after the last one.</source>
            <translation>El primer día del periodo es posterior al último.</translation>
        </message>
        <message>
            <source>The destination is a folder; choose a file name.</source>
            <translation>El destino es una carpeta; elija un nombre de archivo.</translation>
        </message>
        <message>
            <source>The destination is a file; choose a folder.</source>
            <translation>El destino es un archivo; elija una carpeta.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::FirstRunDialog</name>
        <message>
            <source>Welcome to ArmRehab</source>
            <translation>Bienvenido a ArmRehab</translation>
        </message>
        <message>
            <source>This database has no accounts yet. Create the administrator: the administrator adds the therapists and can reset their passwords.</source>
            <translation>Esta base de datos aún no tiene cuentas. Cree el administrador: el administrador da de alta a los terapeutas y puede restablecer sus contraseñas.</translation>
        </message>
        <message>
            <source>&amp;Create administrator</source>
            <translation>&amp;Crear administrador</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::FirstRunLogic</name>
        <message>
            <source>An administrator already exists: log in instead.</source>
            <translation>Ya existe un administrador: inicie sesión.</translation>
        </message>
        <message>
            <source>The administrator could not be created: %1</source>
            <translation>No se pudo crear el administrador: %1</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::FuglMeyerModel</name>
        <message>
            <source>Date</source>
            <translation>Fecha</translation>
        </message>
        <message>
            <source>FMA-UE motor (0–66)</source>
            <translation>FMA-MS motor (0–66)</translation>
        </message>
        <message>
            <source>Notes</source>
            <translation>Notas</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::HistoryLogic</name>
        <message>
            <source>Shoulder abduction</source>
            <translation>Abducción de hombro</translation>
        </message>
        <message>
            <source>Shoulder flexion</source>
            <translation>Flexión de hombro</translation>
        </message>
        <message>
            <source>Shoulder rotation</source>
            <translation>Rotación de hombro</translation>
        </message>
        <message>
            <source>Elbow flexion</source>
            <translation>Flexión de codo</translation>
        </message>
        <message>
            <source>Forearm pronation</source>
            <translation>Pronación de antebrazo</translation>
        </message>
        <message>
            <source>Cannot load the patient's history: %1</source>
            <translation>No se puede cargar el historial del paciente: %1</translation>
        </message>
        <message>
            <source>without trunk restraint</source>
            <translation>sin restricción de tronco</translation>
        </message>
        <message>
            <source>with trunk restraint</source>
            <translation>con restricción de tronco</translation>
        </message>
        <message>
            <source>unaffected side</source>
            <translation>lado no afectado</translation>
        </message>
        <message numerus="yes">
            <source>%1, %2
%3: %4 (%n trial(s))</source>
            <translation>
                <numerusform>%1, %2
%3: %4 (%n ensayo)</numerusform>
                <numerusform>%1, %2
%3: %4 (%n ensayos)</numerusform>
            </translation>
        </message>
        <message>
            <source>Change since baseline: %1 (MDC %2)</source>
            <translation>Cambio desde la sesión basal: %1 (MDC %2)</translation>
        </message>
        <message numerus="yes">
            <source>%1: %n compensation event(s)</source>
            <translation>
                <numerusform>%1: %n evento de compensación</numerusform>
                <numerusform>%1: %n eventos de compensación</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%n alert(s)</source>
            <translation>
                <numerusform>%n alerta</numerusform>
                <numerusform>%n alertas</numerusform>
            </translation>
        </message>
        <message numerus="yes">
            <source>%1 per movement (%n movement(s))</source>
            <translation>
                <numerusform>%1 por movimiento (%n movimiento)</numerusform>
                <numerusform>%1 por movimiento (%n movimientos)</numerusform>
            </translation>
        </message>
        <message>
            <source>%1: FMA-UE motor %2 / 66</source>
            <translation>%1: FMA-MS motor %2 / 66</translation>
        </message>
        <message>
            <source>%1: fewer than two sessions, no change to show</source>
            <translation>%1: menos de dos sesiones, sin cambio que mostrar</translation>
        </message>
        <message>
            <source>%1: %2 → %3, change %4 — %5</source>
            <translation>%1: %2 → %3, cambio %4 — %5</translation>
        </message>
        <message>
            <source>beyond the MDC of %1: a real change</source>
            <translation>supera el MDC de %1: un cambio real</translation>
        </message>
        <message>
            <source>within the MDC of %1: not a detectable change</source>
            <translation>dentro del MDC de %1: no es un cambio detectable</translation>
        </message>
        <message>
            <source>Without trunk restraint</source>
            <translation>Sin restricción de tronco</translation>
        </message>
        <message>
            <source>With trunk restraint</source>
            <translation>Con restricción de tronco</translation>
        </message>
        <message numerus="yes">
            <source>MDC95 %1, measured from %n pair(s) of repeated trials of this patient.</source>
            <translation>
                <numerusform>MDC95 %1, medido a partir de %n par de ensayos repetidos de este paciente.</numerusform>
                <numerusform>MDC95 %1, medido a partir de %n pares de ensayos repetidos de este paciente.</numerusform>
            </translation>
        </message>
        <message>
            <source>MDC %1, set by the clinic.</source>
            <translation>MDC %1, fijado por la clínica.</translation>
        </message>
        <message>
            <source>MDC %1 (default: too few repeated trials to measure it).</source>
            <translation>MDC %1 (valor por defecto: hay muy pocos ensayos repetidos para medirlo).</translation>
        </message>
        <message>
            <source>The Fugl-Meyer score was not saved: %1</source>
            <translation>No se ha guardado la puntuación Fugl-Meyer: %1</translation>
        </message>
        <message>
            <source>Add Fugl-Meyer score</source>
            <translation>Añadir puntuación Fugl-Meyer</translation>
        </message>
        <message>
            <source>No Fugl-Meyer score on %1.</source>
            <translation>No hay puntuación Fugl-Meyer el %1.</translation>
        </message>
        <message>
            <source>Edit Fugl-Meyer score</source>
            <translation>Modificar puntuación Fugl-Meyer</translation>
        </message>
        <message>
            <source>Delete Fugl-Meyer score</source>
            <translation>Eliminar puntuación Fugl-Meyer</translation>
        </message>
        <message>
            <source>Last 30 days</source>
            <translation>Últimos 30 días</translation>
        </message>
        <message>
            <source>Last 3 months</source>
            <translation>Últimos 3 meses</translation>
        </message>
        <message>
            <source>All sessions</source>
            <translation>Todas las sesiones</translation>
        </message>
        <message>
            <source>Custom period</source>
            <translation>Periodo personalizado</translation>
        </message>
        <message>
            <source>The period starts (%1) after it ends (%2).</source>
            <translation>El periodo empieza (%1) después de terminar (%2).</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::HistoryView</name>
        <message>
            <source>Progress of %1, %2</source>
            <translation>Evolución de %1, %2</translation>
        </message>
        <message>
            <source>Progress history: no patient selected</source>
            <translation>Historial de evolución: ningún paciente seleccionado</translation>
        </message>
        <message>
            <source>%1: range of motion per session</source>
            <translation>%1: rango de movimiento por sesión</translation>
        </message>
        <message>
            <source>Range (°)</source>
            <translation>Rango (°)</translation>
        </message>
        <message>
            <source>Normative range (%1)</source>
            <translation>Rango normativo (%1)</translation>
        </message>
        <message>
            <source>Baseline ± MDC</source>
            <translation>Basal ± MDC</translation>
        </message>
        <message>
            <source>Unaffected side</source>
            <translation>Lado no afectado</translation>
        </message>
        <message>
            <source>With trunk restraint</source>
            <translation>Con restricción de tronco</translation>
        </message>
        <message>
            <source>Without trunk restraint</source>
            <translation>Sin restricción de tronco</translation>
        </message>
        <message>
            <source>No session in this period.</source>
            <translation>No hay sesiones en este periodo.</translation>
        </message>
        <message>
            <source>Compensation events per session</source>
            <translation>Eventos de compensación por sesión</translation>
        </message>
        <message>
            <source>Cautions</source>
            <translation>Avisos</translation>
        </message>
        <message>
            <source>Alerts (≥ %1 cm)</source>
            <translation>Alertas (≥ %1 cm)</translation>
        </message>
        <message>
            <source>Events</source>
            <translation>Eventos</translation>
        </message>
        <message>
            <source>Fugl-Meyer (FMA-UE motor)</source>
            <translation>Fugl-Meyer (FMA-MS motor)</translation>
        </message>
        <message>
            <source>FMA-UE motor score</source>
            <translation>Puntuación motora FMA-MS</translation>
        </message>
        <message>
            <source>Change %1 points since %2 — %3</source>
            <translation>Cambio de %1 puntos desde el %2 — %3</translation>
        </message>
        <message>
            <source>beyond the MDC of %1 points</source>
            <translation>supera el MDC de %1 puntos</translation>
        </message>
        <message>
            <source>within the MDC of %1 points</source>
            <translation>dentro del MDC de %1 puntos</translation>
        </message>
        <message>
            <source>No Fugl-Meyer score yet: add one below.</source>
            <translation>Aún no hay puntuaciones Fugl-Meyer: añada una abajo.</translation>
        </message>
        <message>
            <source>One score: add another to see the change.</source>
            <translation>Una sola puntuación: añada otra para ver el cambio.</translation>
        </message>
        <message>
            <source>&amp;Joint:</source>
            <translation>&amp;Articulación:</translation>
        </message>
        <message>
            <source>&amp;Add score</source>
            <translation>&amp;Añadir puntuación</translation>
        </message>
        <message>
            <source>Store the Fugl-Meyer score for the chosen date (undo with Ctrl+Z)</source>
            <translation>Guardar la puntuación Fugl-Meyer de la fecha elegida (deshacer con Ctrl+Z)</translation>
        </message>
        <message>
            <source>&amp;Delete score</source>
            <translation>&amp;Eliminar puntuación</translation>
        </message>
        <message>
            <source>FMA-UE motor score, 0–66</source>
            <translation>Puntuación motora FMA-MS, 0–66</translation>
        </message>
        <message>
            <source>Date of the assessment</source>
            <translation>Fecha de la valoración</translation>
        </message>
        <message>
            <source>Undo the last Fugl-Meyer change</source>
            <translation>Deshacer el último cambio de Fugl-Meyer</translation>
        </message>
        <message>
            <source>Redo the last undone Fugl-Meyer change</source>
            <translation>Rehacer el último cambio de Fugl-Meyer deshecho</translation>
        </message>
        <message>
            <source>first session</source>
            <translation>primera sesión</translation>
        </message>
        <message>
            <source>The start is after the end.</source>
            <translation>El inicio es posterior al final.</translation>
        </message>
        <message>
            <source>&amp;Period:</source>
            <translation>&amp;Periodo:</translation>
        </message>
        <message>
            <source>&amp;From:</source>
            <translation>&amp;Desde:</translation>
        </message>
        <message>
            <source>&amp;To:</source>
            <translation>&amp;Hasta:</translation>
        </message>
        <message>
            <source>Sessions and scores shown: a recent period, all of them, or the dates chosen</source>
            <translation>Sesiones y puntuaciones mostradas: un periodo reciente, todas o las fechas elegidas</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::JointAnglesChart</name>
        <message>
            <source>Joint angles, last %1 s</source>
            <translation>Ángulos articulares, últimos %1 s</translation>
        </message>
        <message>
            <source>Time (s)</source>
            <translation>Tiempo (s)</translation>
        </message>
        <message>
            <source>Angle (°)</source>
            <translation>Ángulo (°)</translation>
        </message>
        <message>
            <source>No data yet: the angles appear once the arm is calibrated and the trial runs.</source>
            <translation>Aún no hay datos: los ángulos aparecen cuando el brazo está calibrado y el ensayo en marcha.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::JointNames</name>
        <message>
            <source>Shoulder abduction</source>
            <translation>Abducción de hombro</translation>
        </message>
        <message>
            <source>Shoulder flexion</source>
            <translation>Flexión de hombro</translation>
        </message>
        <message>
            <source>Shoulder rotation</source>
            <translation>Rotación de hombro</translation>
        </message>
        <message>
            <source>Elbow flexion</source>
            <translation>Flexión de codo</translation>
        </message>
        <message>
            <source>Forearm pronation</source>
            <translation>Pronación de antebrazo</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::LoginDialog</name>
        <message>
            <source>Screen locked — ArmRehab</source>
            <translation>Pantalla bloqueada — ArmRehab</translation>
        </message>
        <message>
            <source>Log in — ArmRehab</source>
            <translation>Iniciar sesión — ArmRehab</translation>
        </message>
        <message>
            <source>The session of %1 is locked. Enter the password to continue, or log in as another user (this logs %1 out).</source>
            <translation>La sesión de %1 está bloqueada. Introduzca la contraseña para continuar, o inicie sesión con otro usuario (esto cierra la sesión de %1).</translation>
        </message>
        <message>
            <source>Log in with your ArmRehab account.</source>
            <translation>Inicie sesión con su cuenta de ArmRehab.</translation>
        </message>
        <message>
            <source>Log-in message</source>
            <translation>Mensaje de inicio de sesión</translation>
        </message>
        <message>
            <source>&amp;User name:</source>
            <translation>&amp;Usuario:</translation>
        </message>
        <message>
            <source>&amp;Password:</source>
            <translation>&amp;Contraseña:</translation>
        </message>
        <message>
            <source>&amp;Unlock</source>
            <translation>&amp;Desbloquear</translation>
        </message>
        <message>
            <source>&amp;Log in</source>
            <translation>&amp;Iniciar sesión</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::LoginLogic</name>
        <message>
            <source>This account is locked after %1 failed log-ins. Try again in %2 min, or ask an administrator to unlock it.</source>
            <translation>Esta cuenta está bloqueada tras %1 intentos fallidos. Vuelva a intentarlo dentro de %2 min o pida a un administrador que la desbloquee.</translation>
        </message>
        <message>
            <source>Enter your user name and password.</source>
            <translation>Introduzca su usuario y contraseña.</translation>
        </message>
        <message>
            <source>This account is deactivated. Ask an administrator to reactivate it.</source>
            <translation>Esta cuenta está desactivada. Pida a un administrador que la reactive.</translation>
        </message>
        <message>
            <source>The user name or password is not correct.</source>
            <translation>El usuario o la contraseña no son correctos.</translation>
        </message>
        <message>
            <source>The database could not check the log-in: %1</source>
            <translation>La base de datos no pudo comprobar el inicio de sesión: %1</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::MainWindow</name>
        <message>
            <source>ArmRehab</source>
            <translation>ArmRehab</translation>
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
            <source>&lt;h3&gt;ArmRehab %1&lt;/h3&gt;&lt;p&gt;Robot-aided upper-limb rehabilitation with live reconstruction of the arm from the robot's handle and two wearable sensors.&lt;/p&gt;&lt;p&gt;Database: %2&lt;/p&gt;</source>
            <translation>&lt;h3&gt;ArmRehab %1&lt;/h3&gt;&lt;p&gt;Rehabilitación de miembro superior asistida por robot, con reconstrucción en directo del brazo a partir del mango del robot y dos sensores portátiles.&lt;/p&gt;&lt;p&gt;Base de datos: %2&lt;/p&gt;</translation>
        </message>
        <message>
            <source> — trunk compensation!</source>
            <translation> — ¡compensación con el tronco!</translation>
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
        <message>
            <source>Record</source>
            <translation>Ficha</translation>
        </message>
        <message>
            <source>History</source>
            <translation>Historial</translation>
        </message>
        <message>
            <source>Start a session for this patient</source>
            <translation>Iniciar una sesión para este paciente</translation>
        </message>
        <message>
            <source>Cannot open the session: %1</source>
            <translation>No se puede abrir la sesión: %1</translation>
        </message>
        <message>
            <source>Logged in: %1</source>
            <translation>Sesión iniciada: %1</translation>
        </message>
        <message>
            <source>Nobody logged in</source>
            <translation>Nadie ha iniciado sesión</translation>
        </message>
        <message>
            <source>Session</source>
            <translation>Sesión</translation>
        </message>
        <message>
            <source>%1: a sensor is missing</source>
            <translation>%1: falta un sensor</translation>
        </message>
        <message>
            <source>&amp;Settings…</source>
            <translation>&amp;Preferencias…</translation>
        </message>
        <message>
            <source>&amp;Session</source>
            <translation>&amp;Sesión</translation>
        </message>
        <message>
            <source>&amp;Administration</source>
            <translation>&amp;Administración</translation>
        </message>
        <message>
            <source>ArmRehab is locked.
Log in to see patients and run sessions.</source>
            <translation>ArmRehab está bloqueado.
Inicie sesión para ver pacientes y realizar sesiones.</translation>
        </message>
        <message>
            <source>&amp;Patients</source>
            <translation>&amp;Pacientes</translation>
        </message>
        <message>
            <source>Upper arm</source>
            <translation>Brazo</translation>
        </message>
        <message>
            <source>Shoulder</source>
            <translation>Hombro</translation>
        </message>
        <message>
            <source>Robot</source>
            <translation>Robot</translation>
        </message>
        <message>
            <source>connecting…</source>
            <translation>conectando…</translation>
        </message>
        <message>
            <source>streaming</source>
            <translation>transmitiendo</translation>
        </message>
        <message>
            <source>reconnecting…</source>
            <translation>reconectando…</translation>
        </message>
        <message>
            <source>failed: %1</source>
            <translation>error: %1</translation>
        </message>
        <message>
            <source>stopped</source>
            <translation>detenido</translation>
        </message>
        <message>
            <source>battery %1 V</source>
            <translation>batería %1 V</translation>
        </message>
        <message>
            <source>loss %1 %</source>
            <translation>pérdida %1 %</translation>
        </message>
        <message>
            <source>last sample %1 s ago</source>
            <translation>última muestra hace %1 s</translation>
        </message>
        <message>
            <source>Progress</source>
            <translation>Evolución</translation>
        </message>
        <message>
            <source>Pa&amp;tient</source>
            <translation>Pa&amp;ciente</translation>
        </message>
        <message>
            <source>&amp;Print Progress Report…</source>
            <translation>&amp;Imprimir informe de evolución…</translation>
        </message>
        <message>
            <source>Export Progress Report as P&amp;DF…</source>
            <translation>Exportar informe de evolución en P&amp;DF…</translation>
        </message>
        <message>
            <source>Export the progress report</source>
            <translation>Exportar el informe de evolución</translation>
        </message>
        <message>
            <source>progress-report.pdf</source>
            <translation>informe-evolucion.pdf</translation>
        </message>
        <message>
            <source>PDF documents (*.pdf)</source>
            <translation>Documentos PDF (*.pdf)</translation>
        </message>
        <message>
            <source>Progress report written to %1</source>
            <translation>Informe de evolución guardado en %1</translation>
        </message>
        <message>
            <source>Export &amp;Research Data…</source>
            <translation>Exportar datos de &amp;investigación…</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::PatientBrowser</name>
        <message>
            <source>The patient could not be reactivated: %1</source>
            <translation>No se pudo reactivar al paciente: %1</translation>
        </message>
        <message>
            <source>The patient could not be deactivated: %1</source>
            <translation>No se pudo desactivar al paciente: %1</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::PatientChoices</name>
        <message>
            <source>Female</source>
            <translation>Mujer</translation>
        </message>
        <message>
            <source>Male</source>
            <translation>Hombre</translation>
        </message>
        <message>
            <source>Other</source>
            <translation>Otro</translation>
        </message>
        <message>
            <source>Unknown</source>
            <translation>Desconocido</translation>
        </message>
        <message>
            <source>Left</source>
            <translation>Izquierdo</translation>
        </message>
        <message>
            <source>Right</source>
            <translation>Derecho</translation>
        </message>
        <message>
            <source>Both</source>
            <translation>Ambos</translation>
        </message>
        <message>
            <source>None</source>
            <translation>Ninguno</translation>
        </message>
        <message>
            <source>Ambidextrous</source>
            <translation>Ambidiestro</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::PatientEditor</name>
        <message>
            <source>record number</source>
            <translation>número de historia</translation>
        </message>
        <message>
            <source>family name</source>
            <translation>apellidos</translation>
        </message>
        <message>
            <source>given name</source>
            <translation>nombre</translation>
        </message>
        <message>
            <source>date of birth</source>
            <translation>fecha de nacimiento</translation>
        </message>
        <message>
            <source>sex</source>
            <translation>sexo</translation>
        </message>
        <message>
            <source>affected side</source>
            <translation>lado afectado</translation>
        </message>
        <message>
            <source>dominant side</source>
            <translation>lado dominante</translation>
        </message>
        <message>
            <source>diagnosis</source>
            <translation>diagnóstico</translation>
        </message>
        <message>
            <source>onset</source>
            <translation>inicio</translation>
        </message>
        <message>
            <source>upper arm length</source>
            <translation>longitud del brazo</translation>
        </message>
        <message>
            <source>forearm length</source>
            <translation>longitud del antebrazo</translation>
        </message>
        <message>
            <source>notes</source>
            <translation>notas</translation>
        </message>
        <message>
            <source>The patient record could not be opened: %1</source>
            <translation>No se pudo abrir la ficha del paciente: %1</translation>
        </message>
        <message>
            <source>Enter a number in cm, e.g. %1.</source>
            <translation>Introduzca un número en cm, p. ej. %1.</translation>
        </message>
        <message>
            <source>Expected between %1 and %2 cm, got %3 cm.</source>
            <translation>Se esperaba entre %1 y %2 cm; se ha introducido %3 cm.</translation>
        </message>
        <message>
            <source>Enter the clinic's record number.</source>
            <translation>Introduzca el número de historia clínica.</translation>
        </message>
        <message>
            <source>At most 40 characters.</source>
            <translation>Como máximo 40 caracteres.</translation>
        </message>
        <message>
            <source>Another patient has this record number.</source>
            <translation>Otro paciente tiene este número de historia.</translation>
        </message>
        <message>
            <source>Enter the family name.</source>
            <translation>Introduzca los apellidos.</translation>
        </message>
        <message>
            <source>The date of birth is in the future.</source>
            <translation>La fecha de nacimiento es posterior a hoy.</translation>
        </message>
        <message>
            <source>Expected a date after 1900.</source>
            <translation>Se esperaba una fecha posterior a 1900.</translation>
        </message>
        <message>
            <source>The onset is in the future.</source>
            <translation>La fecha de inicio es posterior a hoy.</translation>
        </message>
        <message>
            <source>The onset is before the date of birth.</source>
            <translation>La fecha de inicio es anterior a la de nacimiento.</translation>
        </message>
        <message>
            <source>Correct the marked fields first.</source>
            <translation>Corrija primero los campos marcados.</translation>
        </message>
        <message>
            <source>The record could not be saved: %1</source>
            <translation>No se pudo guardar la ficha: %1</translation>
        </message>
        <message>
            <source>caution level</source>
            <translation>nivel de precaución</translation>
        </message>
        <message>
            <source>alert level</source>
            <translation>nivel de alerta</translation>
        </message>
        <message>
            <source>alert share of a movement</source>
            <translation>parte del movimiento para alertar</translation>
        </message>
        <message>
            <source>Enter a number in %, e.g. %1.</source>
            <translation>Introduzca un número en %, p. ej. %1.</translation>
        </message>
        <message>
            <source>Expected between %1 and %2 %, got %3 %.</source>
            <translation>Se esperaba entre %1 y %2 %; se indicó %3 %.</translation>
        </message>
        <message>
            <source>The alert level must be above the caution level (%1 cm).</source>
            <translation>El nivel de alerta debe ser mayor que el de precaución (%1 cm).</translation>
        </message>
        <message>
            <source>The alert level must be above the workstation's caution level (%1 cm).</source>
            <translation>El nivel de alerta debe ser mayor que el de precaución del puesto (%1 cm).</translation>
        </message>
        <message>
            <source>The caution level must be below the workstation's alert level (%1 cm).</source>
            <translation>El nivel de precaución debe ser menor que el de alerta del puesto (%1 cm).</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::PatientEditorWidget</name>
        <message>
            <source>unknown</source>
            <translation>desconocida</translation>
        </message>
        <message>
            <source>e.g. ischaemic stroke, left MCA</source>
            <translation>p. ej. ictus isquémico, ACM izquierda</translation>
        </message>
        <message>
            <source>cm (%1–%2)</source>
            <translation>cm (%1–%2)</translation>
        </message>
        <message>
            <source>acromion to elbow</source>
            <translation>del acromion al codo</translation>
        </message>
        <message>
            <source>elbow to wrist</source>
            <translation>del codo a la muñeca</translation>
        </message>
        <message>
            <source>&amp;Record number:</source>
            <translation>Nº de &amp;historia:</translation>
        </message>
        <message>
            <source>&amp;Family name:</source>
            <translation>&amp;Apellidos:</translation>
        </message>
        <message>
            <source>&amp;Given name:</source>
            <translation>&amp;Nombre:</translation>
        </message>
        <message>
            <source>Date of &amp;birth:</source>
            <translation>Fecha de naci&amp;miento:</translation>
        </message>
        <message>
            <source>Se&amp;x:</source>
            <translation>Se&amp;xo:</translation>
        </message>
        <message>
            <source>&amp;Affected side:</source>
            <translation>Lado a&amp;fectado:</translation>
        </message>
        <message>
            <source>&amp;Dominant side:</source>
            <translation>Lado &amp;dominante:</translation>
        </message>
        <message>
            <source>D&amp;iagnosis:</source>
            <translation>D&amp;iagnóstico:</translation>
        </message>
        <message>
            <source>&amp;Onset:</source>
            <translation>Ini&amp;cio:</translation>
        </message>
        <message>
            <source>Upper ar&amp;m length:</source>
            <translation>Longitud del &amp;brazo:</translation>
        </message>
        <message>
            <source>Forearm leng&amp;th:</source>
            <translation>Longitud del an&amp;tebrazo:</translation>
        </message>
        <message>
            <source>&amp;Notes:</source>
            <translation>N&amp;otas:</translation>
        </message>
        <message>
            <source>&amp;Undo</source>
            <translation>Deshac&amp;er</translation>
        </message>
        <message>
            <source>Re&amp;do</source>
            <translation>Rehace&amp;r</translation>
        </message>
        <message>
            <source>&amp;Save</source>
            <translation>&amp;Guardar</translation>
        </message>
        <message>
            <source>Save the patient record</source>
            <translation>Guardar la ficha del paciente</translation>
        </message>
        <message>
            <source>Save the patient record (%1)</source>
            <translation>Guardar la ficha del paciente (%1)</translation>
        </message>
        <message>
            <source>New patient</source>
            <translation>Nuevo paciente</translation>
        </message>
        <message>
            <source>%1, %2 — record %3</source>
            <translation>%1, %2 — historia %3</translation>
        </message>
        <message>
            <source>Enter at least the record number and the family name.</source>
            <translation>Introduzca al menos el número de historia y los apellidos.</translation>
        </message>
        <message>
            <source>Correct the marked fields to save.</source>
            <translation>Corrija los campos marcados para guardar.</translation>
        </message>
        <message>
            <source>Unsaved changes.</source>
            <translation>Cambios sin guardar.</translation>
        </message>
        <message>
            <source>Saved.</source>
            <translation>Guardado.</translation>
        </message>
        <message>
            <source>% (%1–%2)</source>
            <translation>% (%1–%2)</translation>
        </message>
        <message>
            <source>Trunk-compensation levels (empty: the workstation's)</source>
            <translation>Niveles de compensación de tronco (vacío: los del puesto)</translation>
        </message>
        <message>
            <source>&amp;Caution level:</source>
            <translation>Nivel de &amp;precaución:</translation>
        </message>
        <message>
            <source>A&amp;lert level:</source>
            <translation>Nivel de a&amp;lerta:</translation>
        </message>
        <message>
            <source>Alert when abo&amp;ve it for:</source>
            <translation>Alertar si lo s&amp;upera durante:</translation>
        </message>
        <message>
            <source>workstation: %1</source>
            <translation>puesto: %1</translation>
        </message>
        <message>
            <source>this patient</source>
            <translation>este paciente</translation>
        </message>
        <message>
            <source>workstation</source>
            <translation>puesto</translation>
        </message>
        <message>
            <source>Sessions of this patient use: caution %1 cm (%2), alert %3 cm (%4) for more than %5 % of a movement (%6). The caution tier is not evidence-based for stroke.</source>
            <translation>Las sesiones de este paciente usan: precaución %1 cm (%2), alerta %3 cm (%4) durante más del %5 % de un movimiento (%6). El nivel de precaución no tiene evidencia específica en ictus.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::PatientFilterProxy</name>
        <message>
            <source>Record no.</source>
            <translation>Nº historia</translation>
        </message>
        <message>
            <source>Family name</source>
            <translation>Apellidos</translation>
        </message>
        <message>
            <source>Given name</source>
            <translation>Nombre</translation>
        </message>
        <message>
            <source>Date of birth</source>
            <translation>Fecha de nacimiento</translation>
        </message>
        <message>
            <source>Affected side</source>
            <translation>Lado afectado</translation>
        </message>
        <message>
            <source>Diagnosis</source>
            <translation>Diagnóstico</translation>
        </message>
        <message>
            <source>%1 (inactive)</source>
            <translation>%1 (inactivo)</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::PatientListWidget</name>
        <message>
            <source>Search record number or name (%1)</source>
            <translation>Buscar por nº de historia o nombre (%1)</translation>
        </message>
        <message>
            <source>Search patients</source>
            <translation>Buscar pacientes</translation>
        </message>
        <message>
            <source>Affected side filter</source>
            <translation>Filtro por lado afectado</translation>
        </message>
        <message>
            <source>Any affected side</source>
            <translation>Cualquier lado afectado</translation>
        </message>
        <message>
            <source>Affected: %1</source>
            <translation>Afectado: %1</translation>
        </message>
        <message>
            <source>&amp;New patient…</source>
            <translation>&amp;Nuevo paciente…</translation>
        </message>
        <message>
            <source>Create a patient record</source>
            <translation>Crear una ficha de paciente</translation>
        </message>
        <message>
            <source>&amp;Find patient</source>
            <translation>&amp;Buscar paciente</translation>
        </message>
        <message>
            <source>Search the patient list</source>
            <translation>Buscar en la lista de pacientes</translation>
        </message>
        <message>
            <source>Patients</source>
            <translation>Pacientes</translation>
        </message>
        <message>
            <source>No patients yet. Create the first record to start a session.</source>
            <translation>Aún no hay pacientes. Cree la primera ficha para empezar una sesión.</translation>
        </message>
        <message>
            <source>Create the first patient</source>
            <translation>Crear el primer paciente</translation>
        </message>
        <message>
            <source>No patient matches the filter.</source>
            <translation>Ningún paciente cumple el filtro.</translation>
        </message>
        <message>
            <source>No patient matches “%1”. Check the spelling, or create a new patient (%2).</source>
            <translation>Ningún paciente coincide con «%1». Revise la ortografía o cree un paciente nuevo (%2).</translation>
        </message>
        <message>
            <source>Active patients filter</source>
            <translation>Filtro de pacientes activos</translation>
        </message>
        <message>
            <source>Active patients</source>
            <translation>Pacientes activos</translation>
        </message>
        <message>
            <source>Inactive patients</source>
            <translation>Pacientes inactivos</translation>
        </message>
        <message>
            <source>All patients</source>
            <translation>Todos los pacientes</translation>
        </message>
        <message>
            <source>&amp;Deactivate patient</source>
            <translation>&amp;Desactivar paciente</translation>
        </message>
        <message>
            <source>No active patient. Choose “Inactive patients” or “All patients” to see the others.</source>
            <translation>Ningún paciente activo. Elija «Pacientes inactivos» o «Todos los pacientes» para ver los demás.</translation>
        </message>
        <message>
            <source>&amp;Reactivate patient</source>
            <translation>&amp;Reactivar paciente</translation>
        </message>
        <message>
            <source>Hide the patient from the active list; the record and history stay</source>
            <translation>Quitar al paciente de la lista de activos; la historia y las sesiones se conservan</translation>
        </message>
        <message>
            <source>Show the patient in the active list again</source>
            <translation>Volver a mostrar al paciente en la lista de activos</translation>
        </message>
        <message>
            <source>%1 was deactivated: the record and its sessions are kept. Find it under “Inactive patients”.</source>
            <translation>%1 se ha desactivado: la historia y sus sesiones se conservan. Está en «Pacientes inactivos».</translation>
        </message>
        <message>
            <source>%1 is active again.</source>
            <translation>%1 vuelve a estar activo.</translation>
        </message>
        <message>
            <source>Patients: %1</source>
            <translation>Pacientes: %1</translation>
        </message>
        <message>
            <source>Patients shown: %1 of %2</source>
            <translation>Pacientes mostrados: %1 de %2</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::ReportRenderer</name>
        <message>
            <source>Progress report — %1, %2</source>
            <translation>Informe de evolución — %1, %2</translation>
        </message>
        <message>
            <source>left</source>
            <translation>izquierdo</translation>
        </message>
        <message>
            <source>right</source>
            <translation>derecho</translation>
        </message>
        <message>
            <source>both</source>
            <translation>ambos</translation>
        </message>
        <message>
            <source>none</source>
            <translation>ninguno</translation>
        </message>
        <message>
            <source>unknown</source>
            <translation>desconocido</translation>
        </message>
        <message>
            <source>female</source>
            <translation>mujer</translation>
        </message>
        <message>
            <source>male</source>
            <translation>hombre</translation>
        </message>
        <message>
            <source>other</source>
            <translation>otro</translation>
        </message>
        <message>
            <source>(%1 years)</source>
            <translation>(%1 años)</translation>
        </message>
        <message>
            <source>Patient</source>
            <translation>Paciente</translation>
        </message>
        <message>
            <source>Record number</source>
            <translation>N.º de historia</translation>
        </message>
        <message>
            <source>Date of birth</source>
            <translation>Fecha de nacimiento</translation>
        </message>
        <message>
            <source>Sex</source>
            <translation>Sexo</translation>
        </message>
        <message>
            <source>Affected side</source>
            <translation>Lado afectado</translation>
        </message>
        <message>
            <source>Diagnosis</source>
            <translation>Diagnóstico</translation>
        </message>
        <message>
            <source>Period</source>
            <translation>Periodo</translation>
        </message>
        <message>
            <source>%1 to %2</source>
            <translation>%1 a %2</translation>
        </message>
        <message>
            <source>Sessions</source>
            <translation>Sesiones</translation>
        </message>
        <message>
            <source>Generated on %1</source>
            <translation>Generado el %1</translation>
        </message>
        <message>
            <source>Progress report</source>
            <translation>Informe de evolución</translation>
        </message>
        <message>
            <source>Date</source>
            <translation>Fecha</translation>
        </message>
        <message>
            <source>Arm</source>
            <translation>Brazo</translation>
        </message>
        <message>
            <source>Trials (restrained)</source>
            <translation>Ensayos (con restricción)</translation>
        </message>
        <message>
            <source>Movements</source>
            <translation>Movimientos</translation>
        </message>
        <message>
            <source>Compensation events (alerts)</source>
            <translation>Eventos de compensación (alertas)</translation>
        </message>
        <message>
            <source>Max. shoulder displacement (cm)</source>
            <translation>Desplaz. máx. del hombro (cm)</translation>
        </message>
        <message>
            <source>%1 (°)</source>
            <translation>%1 (°)</translation>
        </message>
        <message>
            <source>No session in this period.</source>
            <translation>No hay sesiones en este periodo.</translation>
        </message>
        <message>
            <source>%1 (other arm)</source>
            <translation>%1 (otro brazo)</translation>
        </message>
        <message>
            <source>Range of motion per session</source>
            <translation>Rango de movimiento por sesión</translation>
        </message>
        <message>
            <source>Whole-trial range of each joint, mean of the session's trials. Blue: without trunk restraint; orange (dashed): with trunk restraint; grey (dotted): the unaffected arm. Green band: normative range for the patient's age group; violet band: baseline ± minimal detectable change (MDC).</source>
            <translation>Rango de cada articulación en todo el ensayo, media de los ensayos de la sesión. Azul: sin restricción de tronco; naranja (discontinua): con restricción de tronco; gris (punteada): el brazo no afectado. Banda verde: rango normativo para el grupo de edad del paciente; banda violeta: basal ± cambio mínimo detectable (MDC).</translation>
        </message>
        <message>
            <source>No ROM recorded for this joint in the period.</source>
            <translation>No hay rango de movimiento registrado para esta articulación en el periodo.</translation>
        </message>
        <message>
            <source>%1: baseline %2°, latest %3°, change %4° — %5</source>
            <translation>%1: basal %2°, última %3°, cambio %4° — %5</translation>
        </message>
        <message>
            <source>beyond the MDC (%1°): a real change</source>
            <translation>supera el MDC (%1°): un cambio real</translation>
        </message>
        <message>
            <source>within the MDC (%1°): not a detectable change</source>
            <translation>dentro del MDC (%1°): no es un cambio detectable</translation>
        </message>
        <message>
            <source>Without restraint</source>
            <translation>Sin restricción</translation>
        </message>
        <message>
            <source>With restraint</source>
            <translation>Con restricción</translation>
        </message>
        <message>
            <source>Normative range %1° (%2).</source>
            <translation>Rango normativo %1° (%2).</translation>
        </message>
        <message>
            <source>Change against baseline</source>
            <translation>Cambio respecto a la sesión basal</translation>
        </message>
        <message>
            <source>The minimal detectable change (MDC) is the smallest change larger than the measurement error: a change at least as large as the MDC is a real change; a smaller one may be noise. The baseline is the first session of the period with that kind of trial.</source>
            <translation>El cambio mínimo detectable (MDC) es el menor cambio que supera el error de medida: un cambio igual o mayor que el MDC es un cambio real; uno menor puede ser ruido. La sesión basal es la primera del periodo con ese tipo de ensayo.</translation>
        </message>
        <message>
            <source>without restraint</source>
            <translation>sin restricción</translation>
        </message>
        <message>
            <source>with restraint</source>
            <translation>con restricción</translation>
        </message>
        <message>
            <source>real change</source>
            <translation>cambio real</translation>
        </message>
        <message>
            <source>within MDC</source>
            <translation>dentro del MDC</translation>
        </message>
        <message>
            <source>fewer than two sessions</source>
            <translation>menos de dos sesiones</translation>
        </message>
        <message>
            <source>Joint</source>
            <translation>Articulación</translation>
        </message>
        <message>
            <source>Trials</source>
            <translation>Ensayos</translation>
        </message>
        <message>
            <source>Baseline</source>
            <translation>Basal</translation>
        </message>
        <message>
            <source>Latest</source>
            <translation>Última</translation>
        </message>
        <message>
            <source>Change</source>
            <translation>Cambio</translation>
        </message>
        <message>
            <source>MDC</source>
            <translation>MDC</translation>
        </message>
        <message>
            <source>Assessment</source>
            <translation>Valoración</translation>
        </message>
        <message>
            <source>MDC95 %1° from %2 pairs of repeated trials (1.96 × RMS difference)</source>
            <translation>MDC95 %1° a partir de %2 pares de ensayos repetidos (1,96 × diferencia cuadrática media)</translation>
        </message>
        <message>
            <source>MDC %1° set by the clinic</source>
            <translation>MDC %1° fijado por la clínica</translation>
        </message>
        <message>
            <source>MDC %1° by default (too few repeated trials to measure it)</source>
            <translation>MDC %1° por defecto (hay muy pocos ensayos repetidos para medirlo)</translation>
        </message>
        <message>
            <source>Trunk compensation</source>
            <translation>Compensación del tronco</translation>
        </message>
        <message>
            <source>Left: events per session (dark: alerts, ≥ %1 cm shoulder displacement). Right: affected-side events per target direction (T1 = right, counter-clockwise, seen from above): %2 alerts, %3 cautions.</source>
            <translation>Izquierda: eventos por sesión (oscuro: alertas, desplazamiento del hombro ≥ %1 cm). Derecha: eventos del lado afectado por dirección del objetivo (T1 = derecha, en sentido antihorario, visto desde arriba): %2 alertas, %3 avisos.</translation>
        </message>
        <message>
            <source>%1 without a target.</source>
            <translation>%1 sin objetivo.</translation>
        </message>
        <message>
            <source>Fugl-Meyer assessment (FMA-UE motor, 0–66)</source>
            <translation>Valoración Fugl-Meyer (FMA-MS motor, 0–66)</translation>
        </message>
        <message>
            <source>No Fugl-Meyer score in this period.</source>
            <translation>No hay puntuaciones Fugl-Meyer en este periodo.</translation>
        </message>
        <message>
            <source>From %1 to %2 points (%3) — %4. Severity: mild ≥ 54, moderate 35–53, severe &lt; 35.</source>
            <translation>De %1 a %2 puntos (%3) — %4. Gravedad: leve ≥ 54, moderada 35–53, grave &lt; 35.</translation>
        </message>
        <message>
            <source>beyond the MDC of %1 points: a real change</source>
            <translation>supera el MDC de %1 puntos: un cambio real</translation>
        </message>
        <message>
            <source>within the MDC of %1 points</source>
            <translation>dentro del MDC de %1 puntos</translation>
        </message>
        <message>
            <source>Fewer than two scores in the period: no change to show. Severity: mild ≥ 54, moderate 35–53, severe &lt; 35.</source>
            <translation>Menos de dos puntuaciones en el periodo: sin cambio que mostrar. Gravedad: leve ≥ 54, moderada 35–53, grave &lt; 35.</translation>
        </message>
        <message>
            <source>Therapist's notes</source>
            <translation>Notas del terapeuta</translation>
        </message>
        <message>
            <source>Therapist</source>
            <translation>Terapeuta</translation>
        </message>
        <message>
            <source>Signature</source>
            <translation>Firma</translation>
        </message>
        <message>
            <source>Record %1 · %2 to %3</source>
            <translation>Historia %1 · %2 a %3</translation>
        </message>
        <message>
            <source>Progress report — %1</source>
            <translation>Informe de evolución — %1</translation>
        </message>
        <message>
            <source>Page %1 of %2</source>
            <translation>Página %1 de %2</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::RomChart</name>
        <message>
            <source>Range of motion so far (°)</source>
            <translation>Rango de movimiento hasta ahora (°)</translation>
        </message>
        <message>
            <source>This trial</source>
            <translation>Este ensayo</translation>
        </message>
        <message>
            <source>Previous session (%1)</source>
            <translation>Sesión anterior (%1)</translation>
        </message>
        <message>
            <source>Previous session</source>
            <translation>Sesión anterior</translation>
        </message>
        <message>
            <source>Range (°)</source>
            <translation>Rango (°)</translation>
        </message>
        <message>
            <source>No previous session for this patient: nothing to compare with yet.</source>
            <translation>Este paciente no tiene sesiones anteriores: todavía no hay con qué comparar.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::RouletteWidget</name>
        <message>
            <source>Roulette game</source>
            <translation>Juego de la ruleta</translation>
        </message>
        <message>
            <source>Get ready</source>
            <translation>Prepárese</translation>
        </message>
        <message>
            <source>Bring the wrench to the centre</source>
            <translation>Lleve la llave al centro</translation>
        </message>
        <message>
            <source>Reach for the lit box</source>
            <translation>Alcance la caja iluminada</translation>
        </message>
        <message>
            <source>Hold still to pick it up</source>
            <translation>Quédese quieto para cogerla</translation>
        </message>
        <message>
            <source>Bring the box to the centre</source>
            <translation>Lleve la caja al centro</translation>
        </message>
        <message>
            <source>Well done!</source>
            <translation>¡Muy bien!</translation>
        </message>
        <message>
            <source>Great, that was quick!</source>
            <translation>¡Estupendo, qué rápido!</translation>
        </message>
        <message>
            <source>Halfway there, keep going!</source>
            <translation>¡Ya va por la mitad, siga así!</translation>
        </message>
        <message>
            <source>Just one more box!</source>
            <translation>¡Solo falta una caja!</translation>
        </message>
        <message>
            <source>Trial complete. Great work!</source>
            <translation>Ensayo terminado. ¡Gran trabajo!</translation>
        </message>
        <message>
            <source>Paused. Rest a moment</source>
            <translation>En pausa. Descanse un momento</translation>
        </message>
        <message>
            <source>The trial has stopped</source>
            <translation>El ensayo se ha detenido</translation>
        </message>
        <message>
            <source>Waiting for the exercise</source>
            <translation>Esperando el ejercicio</translation>
        </message>
        <message>
            <source>Score: %1</source>
            <translation>Puntos: %1</translation>
        </message>
        <message>
            <source>Boxes: %1 of %2</source>
            <translation>Cajas: %1 de %2</translation>
        </message>
        <message>
            <source>Paused</source>
            <translation>En pausa</translation>
        </message>
        <message>
            <source>Score: %1 of %2</source>
            <translation>Puntos: %1 de %2</translation>
        </message>
        <message>
            <source>Stopped</source>
            <translation>Detenido</translation>
        </message>
        <message>
            <source>Sit back: keep your back against the chair</source>
            <translation>Siéntese bien: mantenga la espalda apoyada en la silla</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::RouletteWindow</name>
        <message>
            <source>ArmRehab: roulette</source>
            <translation>ArmRehab: ruleta</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::SessionHistoryDisplay</name>
        <message>
            <source>yes</source>
            <translation>sí</translation>
        </message>
        <message>
            <source>no</source>
            <translation>no</translation>
        </message>
        <message>
            <source>%1 cm</source>
            <translation>%1 cm</translation>
        </message>
        <message>
            <source>Date</source>
            <translation>Fecha</translation>
        </message>
        <message>
            <source>Therapist</source>
            <translation>Terapeuta</translation>
        </message>
        <message>
            <source>Arm</source>
            <translation>Brazo</translation>
        </message>
        <message>
            <source>Trials</source>
            <translation>Ensayos</translation>
        </message>
        <message>
            <source>Movements</source>
            <translation>Movimientos</translation>
        </message>
        <message>
            <source>Trunk restraint</source>
            <translation>Sujeción de tronco</translation>
        </message>
        <message>
            <source>Max. shoulder displacement</source>
            <translation>Desplaz. máx. del hombro</translation>
        </message>
        <message>
            <source>Compensation events</source>
            <translation>Eventos de compensación</translation>
        </message>
        <message>
            <source>Recording</source>
            <translation>Grabación</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::SessionHistoryWidget</name>
        <message>
            <source>Sessions</source>
            <translation>Sesiones</translation>
        </message>
        <message>
            <source>&amp;Open summary</source>
            <translation>&amp;Abrir resumen</translation>
        </message>
        <message>
            <source>Show the results of the selected session (Enter)</source>
            <translation>Mostrar los resultados de la sesión seleccionada (Intro)</translation>
        </message>
        <message>
            <source>Sessions of %1</source>
            <translation>Sesiones de %1</translation>
        </message>
        <message>
            <source>Choose a patient to see their sessions.</source>
            <translation>Elija un paciente para ver sus sesiones.</translation>
        </message>
        <message>
            <source>No sessions yet for this patient.</source>
            <translation>Este paciente aún no tiene sesiones.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::SessionPage</name>
        <message>
            <source>Abort the session?</source>
            <translation>¿Interrumpir la sesión?</translation>
        </message>
        <message>
            <source>The trial in progress is stored as aborted; everything recorded so far is kept.</source>
            <translation>El ensayo en curso se guarda como interrumpido; se conserva todo lo registrado hasta ahora.</translation>
        </message>
        <message>
            <source>Recording to replay</source>
            <translation>Registro que reproducir</translation>
        </message>
        <message>
            <source>Trial %1 with trunk restraint</source>
            <translation>Ensayo %1 con sujeción del tronco</translation>
        </message>
        <message>
            <source>Choose a patient in the patient list first.</source>
            <translation>Elija primero un paciente en la lista de pacientes.</translation>
        </message>
        <message>
            <source>Choose the recording to replay.</source>
            <translation>Elija el registro que desea reproducir.</translation>
        </message>
        <message>
            <source>The session could not go on: %1</source>
            <translation>La sesión no pudo continuar: %1</translation>
        </message>
        <message>
            <source>%1 s left</source>
            <translation>quedan %1 s</translation>
        </message>
        <message>
            <source>still</source>
            <translation>quieto</translation>
        </message>
        <message>
            <source>moving</source>
            <translation>en movimiento</translation>
        </message>
        <message>
            <source>Movement %1 of %2</source>
            <translation>Movimiento %1 de %2</translation>
        </message>
        <message>
            <source>New session</source>
            <translation>Nueva sesión</translation>
        </message>
        <message>
            <source>Patient: %1</source>
            <translation>Paciente: %1</translation>
        </message>
        <message>
            <source>No patient chosen yet</source>
            <translation>Todavía no se ha elegido ningún paciente</translation>
        </message>
        <message>
            <source>&amp;Arm</source>
            <translation>&amp;Brazo</translation>
        </message>
        <message>
            <source>Right arm</source>
            <translation>Brazo derecho</translation>
        </message>
        <message>
            <source>Left arm</source>
            <translation>Brazo izquierdo</translation>
        </message>
        <message>
            <source>S&amp;ource</source>
            <translation>&amp;Origen</translation>
        </message>
        <message>
            <source>Virtual patient (simulation)</source>
            <translation>Paciente virtual (simulación)</translation>
        </message>
        <message>
            <source>Replay a recording</source>
            <translation>Reproducir un registro</translation>
        </message>
        <message>
            <source>Paired sensors and robot</source>
            <translation>Sensores emparejados y robot</translation>
        </message>
        <message>
            <source>Session folder</source>
            <translation>Carpeta de la sesión</translation>
        </message>
        <message>
            <source>&amp;Browse…</source>
            <translation>&amp;Examinar…</translation>
        </message>
        <message>
            <source>Playback &amp;speed</source>
            <translation>&amp;Velocidad de reproducción</translation>
        </message>
        <message>
            <source>&amp;Trials</source>
            <translation>&amp;Ensayos</translation>
        </message>
        <message>
            <source>&amp;Start session</source>
            <translation>&amp;Iniciar sesión</translation>
        </message>
        <message>
            <source>Stillness</source>
            <translation>Quietud</translation>
        </message>
        <message>
            <source>Preparing…</source>
            <translation>Preparando…</translation>
        </message>
        <message>
            <source>Simulating the virtual patient for the game's targets.</source>
            <translation>Simulando el paciente virtual para los objetivos del juego.</translation>
        </message>
        <message>
            <source>Opening the recording.</source>
            <translation>Abriendo el registro.</translation>
        </message>
        <message>
            <source>Calibration 1/2: sensor on the dock</source>
            <translation>Calibración 1/2: sensor en la base</translation>
        </message>
        <message>
            <source>Leave the shoulder sensor on the robot's dock and do not touch it.</source>
            <translation>Deje el sensor del hombro en la base del robot y no lo toque.</translation>
        </message>
        <message>
            <source>Calibration: sensor to the shoulder</source>
            <translation>Calibración: sensor al hombro</translation>
        </message>
        <message>
            <source>Strap the shoulder sensor on the patient's shoulder.</source>
            <translation>Sujete el sensor del hombro en el hombro del paciente.</translation>
        </message>
        <message>
            <source>Calibration 2/2: reference pose</source>
            <translation>Calibración 2/2: postura de referencia</translation>
        </message>
        <message>
            <source>The patient holds the reference posture still: upper arm hanging, elbow at 90°, hand on the handle.</source>
            <translation>El paciente mantiene quieta la postura de referencia: brazo colgando, codo a 90°, mano en el mango.</translation>
        </message>
        <message>
            <source>Ready for trial %1 of %2</source>
            <translation>Listo para el ensayo %1 de %2</translation>
        </message>
        <message>
            <source>With trunk restraint. Press Start trial (F5) when the patient is ready.</source>
            <translation>Con sujeción del tronco. Pulse Iniciar ensayo (F5) cuando el paciente esté listo.</translation>
        </message>
        <message>
            <source>Without trunk restraint. Press Start trial (F5) when the patient is ready.</source>
            <translation>Sin sujeción del tronco. Pulse Iniciar ensayo (F5) cuando el paciente esté listo.</translation>
        </message>
        <message>
            <source>Trial %1 of %2</source>
            <translation>Ensayo %1 de %2</translation>
        </message>
        <message>
            <source>Space pauses, Esc aborts.</source>
            <translation>Espacio pausa, Esc interrumpe.</translation>
        </message>
        <message>
            <source>Trial %1 paused</source>
            <translation>Ensayo %1 en pausa</translation>
        </message>
        <message>
            <source>Press Space to resume.</source>
            <translation>Pulse Espacio para continuar.</translation>
        </message>
        <message>
            <source>Analysing trial %1…</source>
            <translation>Analizando el ensayo %1…</translation>
        </message>
        <message>
            <source>Reconstructing the recording at full accuracy.</source>
            <translation>Reconstruyendo el registro con la máxima precisión.</translation>
        </message>
        <message>
            <source>Trial %1 done</source>
            <translation>Ensayo %1 terminado</translation>
        </message>
        <message>
            <source>Next trial: F6. End the session: Ctrl+E.</source>
            <translation>Siguiente ensayo: F6. Terminar la sesión: Ctrl+E.</translation>
        </message>
        <message>
            <source>Last trial done. F6 ends the session.</source>
            <translation>Último ensayo terminado. F6 termina la sesión.</translation>
        </message>
        <message>
            <source>Session finished</source>
            <translation>Sesión terminada</translation>
        </message>
        <message>
            <source>The results are stored in the patient's history.</source>
            <translation>Los resultados se han guardado en el historial del paciente.</translation>
        </message>
        <message>
            <source>Session aborted</source>
            <translation>Sesión interrumpida</translation>
        </message>
        <message>
            <source>Everything recorded until the abort is kept; the trial is marked aborted.</source>
            <translation>Se conserva todo lo registrado hasta la interrupción; el ensayo queda marcado como interrumpido.</translation>
        </message>
        <message>
            <source>Start trial (F5)</source>
            <translation>Iniciar ensayo (F5)</translation>
        </message>
        <message>
            <source>Resume (Space)</source>
            <translation>Continuar (Espacio)</translation>
        </message>
        <message>
            <source>Pause (Space)</source>
            <translation>Pausa (Espacio)</translation>
        </message>
        <message>
            <source>Next trial (F6)</source>
            <translation>Siguiente ensayo (F6)</translation>
        </message>
        <message>
            <source>Done (F6)</source>
            <translation>Hecho (F6)</translation>
        </message>
        <message>
            <source>End session (Ctrl+E)</source>
            <translation>Terminar sesión (Ctrl+E)</translation>
        </message>
        <message>
            <source>Abort (Esc)</source>
            <translation>Interrumpir (Esc)</translation>
        </message>
        <message>
            <source>&amp;Start Trial</source>
            <translation>&amp;Iniciar ensayo</translation>
        </message>
        <message>
            <source>&amp;Pause / Resume</source>
            <translation>&amp;Pausa / continuar</translation>
        </message>
        <message>
            <source>&amp;Next Trial</source>
            <translation>&amp;Siguiente ensayo</translation>
        </message>
        <message>
            <source>&amp;Abort Session</source>
            <translation>I&amp;nterrumpir sesión</translation>
        </message>
        <message>
            <source>&amp;End Session</source>
            <translation>&amp;Terminar sesión</translation>
        </message>
        <message>
            <source>&amp;Robot (host:port)</source>
            <translation>&amp;Robot (host:puerto)</translation>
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
            <source>robot</source>
            <translation>robot</translation>
        </message>
        <message>
            <source>%1: %2</source>
            <translation>%1: %2</translation>
        </message>
        <message>
            <source>No remembered pairing on this workstation: the calibration wizard starts with the pairing (Bluetooth units and serial ports).</source>
            <translation>No hay ningún emparejamiento recordado en este puesto: el asistente de calibración empieza por el emparejamiento (unidades Bluetooth y puertos serie).</translation>
        </message>
        <message>
            <source>Remembered pairing (offered first in the calibration wizard): %1.</source>
            <translation>Emparejamiento recordado (se ofrece primero en el asistente de calibración): %1.</translation>
        </message>
        <message>
            <source>Calibration</source>
            <translation>Calibración</translation>
        </message>
        <message>
            <source>Follow the calibration wizard: pair the sensors and the robot, then the self-checks, the dock, the placement, the lengths and the reference pose.</source>
            <translation>Siga el asistente de calibración: empareje los sensores y el robot; después, las autocomprobaciones, la base, la colocación, las longitudes y la postura de referencia.</translation>
        </message>
        <message>
            <source>Follow the calibration wizard: the virtual patient does what each step asks.</source>
            <translation>Siga el asistente de calibración: el paciente virtual hace lo que pide cada paso.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::SessionRunner</name>
        <message>
            <source>expected at least one trial, got none</source>
            <translation>se esperaba al menos un ensayo y no hay ninguno</translation>
        </message>
        <message>
            <source>log in before starting a session</source>
            <translation>inicie sesión antes de empezar una sesión de terapia</translation>
        </message>
        <message>
            <source>choose a patient before starting a session</source>
            <translation>elija un paciente antes de empezar una sesión</translation>
        </message>
        <message>
            <source>expected a playback speed &gt; 0, got %1</source>
            <translation>se esperaba una velocidad de reproducción &gt; 0 y se obtuvo %1</translation>
        </message>
        <message>
            <source>no folder for the session's recording</source>
            <translation>no hay carpeta para el registro de la sesión</translation>
        </message>
        <message>
            <source>cannot open the recording %1: %2</source>
            <translation>no se puede abrir el registro %1: %2</translation>
        </message>
        <message>
            <source>the virtual patient could not be simulated: %1</source>
            <translation>no se pudo simular el paciente virtual: %1</translation>
        </message>
        <message>
            <source>the source has no session facts (meta.json)</source>
            <translation>la fuente no tiene los datos de la sesión (meta.json)</translation>
        </message>
        <message>
            <source>cannot create the folder %1</source>
            <translation>no se puede crear la carpeta %1</translation>
        </message>
        <message>
            <source>cannot record the session: %1</source>
            <translation>no se puede registrar la sesión: %1</translation>
        </message>
        <message>
            <source>The recording stopped: %1</source>
            <translation>El registro se detuvo: %1</translation>
        </message>
        <message>
            <source>cannot store the session: %1</source>
            <translation>no se puede guardar la sesión: %1</translation>
        </message>
        <message>
            <source>the roulette cannot be set up: %1</source>
            <translation>no se puede preparar la ruleta: %1</translation>
        </message>
        <message>
            <source>cannot store trial %1: %2</source>
            <translation>no se puede guardar el ensayo %1: %2</translation>
        </message>
        <message>
            <source>Check the unit's configuration, then start a new session: this recording cannot be analysed as it is.</source>
            <translation>Revise la configuración del sensor y empiece una sesión nueva: esta grabación no se puede analizar tal como está.</translation>
        </message>
        <message>
            <source>Upper-arm sensor: the accelerometer reads about 1 at rest instead of 9.81 m/s² — it streams in g, not m/s².</source>
            <translation>Sensor del brazo: en reposo el acelerómetro marca alrededor de 1 en lugar de 9,81 m/s²; envía en g, no en m/s².</translation>
        </message>
        <message>
            <source>Shoulder sensor: the accelerometer reads about 1 at rest instead of 9.81 m/s² — it streams in g, not m/s².</source>
            <translation>Sensor del hombro: en reposo el acelerómetro marca alrededor de 1 en lugar de 9,81 m/s²; envía en g, no en m/s².</translation>
        </message>
        <message>
            <source>Shoulder sensor: the gyroscope reads rates no arm can reach — it streams in degrees per second, not rad/s.</source>
            <translation>Sensor del hombro: el giroscopio marca velocidades que ningún brazo alcanza; envía en grados por segundo, no en rad/s.</translation>
        </message>
        <message>
            <source>Shoulder sensor: the magnetometer does not read an Earth field of 20–70 µT — it streams in gauss or nT, not µT.</source>
            <translation>Sensor del hombro: el magnetómetro no marca un campo terrestre de 20–70 µT; envía en gauss o nT, no en µT.</translation>
        </message>
        <message>
            <source>Upper-arm sensor: the accelerometer at rest does not read gravity. Check that the unit is strapped firmly and working.</source>
            <translation>Sensor del brazo: en reposo el acelerómetro no marca la gravedad. Compruebe que el sensor está bien sujeto y funciona.</translation>
        </message>
        <message>
            <source>Shoulder sensor: the accelerometer at rest does not read gravity. Check that the unit is strapped firmly and working.</source>
            <translation>Sensor del hombro: en reposo el acelerómetro no marca la gravedad. Compruebe que el sensor está bien sujeto y funciona.</translation>
        </message>
        <message>
            <source>Shoulder sensor: the magnetic field is outside the Earth's range (20–70 µT). Move magnets, phones and metal away from the sensor.</source>
            <translation>Sensor del hombro: el campo magnético está fuera del rango terrestre (20–70 µT). Aleje imanes, teléfonos y metales del sensor.</translation>
        </message>
        <message>
            <source>the nominal session facts could not be computed: %1</source>
            <translation>no se han podido calcular los datos nominales de la sesión: %1</translation>
        </message>
        <message>
            <source>virtual patient (shoulder)</source>
            <translation>paciente virtual (hombro)</translation>
        </message>
        <message>
            <source>no calibration is running</source>
            <translation>no hay ninguna calibración en curso</translation>
        </message>
        <message>
            <source>the calibration is not complete: %1</source>
            <translation>la calibración no está completa: %1</translation>
        </message>
        <message>
            <source>cannot write the session's meta.json: %1</source>
            <translation>no se puede escribir el meta.json de la sesión: %1</translation>
        </message>
        <message>
            <source>The calibration is used but could not be stored: %1</source>
            <translation>La calibración se usa, pero no se ha podido guardar: %1</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::SessionSummaryDialog</name>
        <message>
            <source>Session summary</source>
            <translation>Resumen de la sesión</translation>
        </message>
        <message>
            <source>no results were stored for this trial</source>
            <translation>no se guardaron resultados para este ensayo</translation>
        </message>
        <message>
            <source>Trial %1 (aborted)</source>
            <translation>Ensayo %1 (interrumpido)</translation>
        </message>
        <message>
            <source>Trial %1</source>
            <translation>Ensayo %1</translation>
        </message>
        <message>
            <source>This session has no trials.</source>
            <translation>Esta sesión no tiene ensayos.</translation>
        </message>
        <message>
            <source>&amp;Export…</source>
            <translation>&amp;Exportar…</translation>
        </message>
        <message>
            <source>Research formats: CSV, OpenSim (.mot, .sto, .trc), HL7 FHIR</source>
            <translation>Formatos de investigación: CSV, OpenSim (.mot, .sto, .trc), HL7 FHIR</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::SettingsDialog</name>
        <message>
            <source>Settings</source>
            <translation>Ajustes</translation>
        </message>
        <message>
            <source> cm</source>
            <translation> cm</translation>
        </message>
        <message>
            <source>A therapist-set tier below the alert; not evidence-based for stroke.</source>
            <translation>Nivel previo a la alerta fijado por el terapeuta; sin evidencia específica en ictus.</translation>
        </message>
        <message>
            <source> % of the movement</source>
            <translation> % del movimiento</translation>
        </message>
        <message>
            <source> min</source>
            <translation> min</translation>
        </message>
        <message>
            <source>Play a sound on alerts</source>
            <translation>Reproducir un sonido en las alertas</translation>
        </message>
        <message>
            <source>Show a cue to the patient in the game</source>
            <translation>Mostrar un aviso al paciente en el juego</translation>
        </message>
        <message>
            <source>Second monitor when attached, otherwise a tab</source>
            <translation>Segundo monitor si está conectado; si no, una pestaña</translation>
        </message>
        <message>
            <source>Always a tab of the main window</source>
            <translation>Siempre una pestaña de la ventana principal</translation>
        </message>
        <message>
            <source>Monitor %1: %2 (%3 × %4)</source>
            <translation>Monitor %1: %2 (%3 × %4)</translation>
        </message>
        <message>
            <source>General</source>
            <translation>General</translation>
        </message>
        <message>
            <source>La&amp;nguage:</source>
            <translation>&amp;Idioma:</translation>
        </message>
        <message>
            <source>&amp;Lock the screen after:</source>
            <translation>&amp;Bloquear la pantalla tras:</translation>
        </message>
        <message>
            <source>Trunk compensation</source>
            <translation>Compensación de tronco</translation>
        </message>
        <message>
            <source>&amp;Caution at shoulder displacement:</source>
            <translation>&amp;Precaución con un desplazamiento del hombro de:</translation>
        </message>
        <message>
            <source>&amp;Alert at shoulder displacement:</source>
            <translation>&amp;Alerta con un desplazamiento del hombro de:</translation>
        </message>
        <message>
            <source>Alert when above it for &amp;more than:</source>
            <translation>Alertar si lo supera durante &amp;más del:</translation>
        </message>
        <message>
            <source>Feedback and game</source>
            <translation>Avisos y juego</translation>
        </message>
        <message>
            <source>Show the &amp;game on:</source>
            <translation>Mostrar el &amp;juego en:</translation>
        </message>
        <message>
            <source>Monitor %1 (not attached)</source>
            <translation>Monitor %1 (no conectado)</translation>
        </message>
        <message>
            <source>The new language applies as soon as the settings are saved.</source>
            <translation>El nuevo idioma se aplica en cuanto se guardan los ajustes.</translation>
        </message>
        <message>
            <source>Defaults: alert above 10 cm for more than 20 % of a movement (Passon 2020). They apply to every patient whose record does not set levels of their own.</source>
            <translation>Valores por defecto: alerta por encima de 10 cm durante más del 20 % de un movimiento (Passon 2020). Se aplican a todos los pacientes cuya historia no fije niveles propios.</translation>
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
        <name>armrehab::ui::TrialSummaryWidget</name>
        <message>
            <source>Shoulder abduction</source>
            <translation>Abducción del hombro</translation>
        </message>
        <message>
            <source>Shoulder flexion</source>
            <translation>Flexión del hombro</translation>
        </message>
        <message>
            <source>Shoulder rotation</source>
            <translation>Rotación del hombro</translation>
        </message>
        <message>
            <source>Elbow flexion</source>
            <translation>Flexión del codo</translation>
        </message>
        <message>
            <source>Forearm pronation</source>
            <translation>Pronación del antebrazo</translation>
        </message>
        <message>
            <source>Trial summary</source>
            <translation>Resumen del ensayo</translation>
        </message>
        <message>
            <source>Trial %1 — with trunk restraint</source>
            <translation>Ensayo %1 — con sujeción del tronco</translation>
        </message>
        <message>
            <source>Trial %1 — without trunk restraint</source>
            <translation>Ensayo %1 — sin sujeción del tronco</translation>
        </message>
        <message>
            <source>Joint</source>
            <translation>Articulación</translation>
        </message>
        <message>
            <source>Range of motion (°)</source>
            <translation>Rango de movimiento (°)</translation>
        </message>
        <message>
            <source>Min … max (°)</source>
            <translation>Mín … máx (°)</translation>
        </message>
        <message>
            <source>Movement</source>
            <translation>Movimiento</translation>
        </message>
        <message>
            <source>Target</source>
            <translation>Objetivo</translation>
        </message>
        <message>
            <source>Duration (s)</source>
            <translation>Duración (s)</translation>
        </message>
        <message>
            <source>Shoulder moved (cm)</source>
            <translation>Desplazamiento del hombro (cm)</translation>
        </message>
        <message>
            <source>Elbow ROM (°)</source>
            <translation>ROM del codo (°)</translation>
        </message>
        <message>
            <source>Abduction ROM (°)</source>
            <translation>ROM de abducción (°)</translation>
        </message>
        <message>
            <source>No results for this trial: %1</source>
            <translation>No hay resultados para este ensayo: %1</translation>
        </message>
        <message>
            <source>%1 of %2 movements</source>
            <translation>%1 de %2 movimientos</translation>
        </message>
        <message>
            <source>shoulder moved up to %1 cm</source>
            <translation>el hombro se desplazó hasta %1 cm</translation>
        </message>
        <message>
            <source>stopped early (aborted)</source>
            <translation>detenido antes de tiempo (interrumpido)</translation>
        </message>
        <message>
            <source>not observed</source>
            <translation>no observado</translation>
        </message>
        <message>
            <source>No trunk compensation in this trial.</source>
            <translation>Sin compensación del tronco en este ensayo.</translation>
        </message>
        <message numerus="yes">
            <source>Trunk compensation: %n event(s).</source>
            <translation>
                <numerusform>Compensación del tronco: %n evento.</numerusform>
                <numerusform>Compensación del tronco: %n eventos.</numerusform>
            </translation>
        </message>
        <message>
            <source>Flexion ROM (°)</source>
            <translation>ROM de flexión (°)</translation>
        </message>
        <message>
            <source>Rotation ROM (°)</source>
            <translation>ROM de rotación (°)</translation>
        </message>
        <message>
            <source>Pronation ROM (°)</source>
            <translation>ROM de pronación (°)</translation>
        </message>
        <message>
            <source>—</source>
            <translation>—</translation>
        </message>
        <message>
            <source>Not observed in this movement: a sensor was missing or its readings were left out.</source>
            <translation>No observado en este movimiento: faltaba un sensor o sus lecturas se descartaron.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::UserAdminModel</name>
        <message>
            <source>Only an administrator can manage accounts.</source>
            <translation>Solo un administrador puede gestionar cuentas.</translation>
        </message>
        <message>
            <source>The change could not be saved: %1</source>
            <translation>No se pudo guardar el cambio: %1</translation>
        </message>
        <message>
            <source>The user name '%1' is taken.</source>
            <translation>El usuario «%1» ya existe.</translation>
        </message>
        <message>
            <source>Select an account first.</source>
            <translation>Seleccione primero una cuenta.</translation>
        </message>
        <message>
            <source>You cannot deactivate your own account.</source>
            <translation>No puede desactivar su propia cuenta.</translation>
        </message>
        <message>
            <source>Administrator</source>
            <translation>Administrador</translation>
        </message>
        <message>
            <source>Therapist</source>
            <translation>Terapeuta</translation>
        </message>
        <message>
            <source>Deactivated</source>
            <translation>Desactivada</translation>
        </message>
        <message>
            <source>Locked until %1</source>
            <translation>Bloqueada hasta las %1</translation>
        </message>
        <message>
            <source>Active</source>
            <translation>Activa</translation>
        </message>
        <message>
            <source>User name</source>
            <translation>Usuario</translation>
        </message>
        <message>
            <source>Name</source>
            <translation>Nombre</translation>
        </message>
        <message>
            <source>Role</source>
            <translation>Rol</translation>
        </message>
        <message>
            <source>Status</source>
            <translation>Estado</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::UserManagementDialog</name>
        <message>
            <source>Accounts — ArmRehab</source>
            <translation>Cuentas — ArmRehab</translation>
        </message>
        <message>
            <source>Accounts</source>
            <translation>Cuentas</translation>
        </message>
        <message>
            <source>&amp;New therapist…</source>
            <translation>&amp;Nuevo terapeuta…</translation>
        </message>
        <message>
            <source>Create a therapist account (%1)</source>
            <translation>Crear una cuenta de terapeuta (%1)</translation>
        </message>
        <message>
            <source>&amp;Reset password…</source>
            <translation>&amp;Restablecer contraseña…</translation>
        </message>
        <message>
            <source>&amp;Deactivate</source>
            <translation>&amp;Desactivar</translation>
        </message>
        <message>
            <source>Un&amp;lock</source>
            <translation>Desb&amp;loquear</translation>
        </message>
        <message>
            <source>Re&amp;activate</source>
            <translation>Re&amp;activar</translation>
        </message>
        <message>
            <source>New therapist — ArmRehab</source>
            <translation>Nuevo terapeuta — ArmRehab</translation>
        </message>
        <message>
            <source>The therapist logs in with this user name and password; tell them the password in person.</source>
            <translation>El terapeuta inicia sesión con este usuario y contraseña; comuníquele la contraseña en persona.</translation>
        </message>
        <message>
            <source>&amp;Create account</source>
            <translation>&amp;Crear cuenta</translation>
        </message>
        <message>
            <source>Account %1 created.</source>
            <translation>Cuenta %1 creada.</translation>
        </message>
        <message>
            <source>Select an account first.</source>
            <translation>Seleccione primero una cuenta.</translation>
        </message>
        <message>
            <source>Reset password — ArmRehab</source>
            <translation>Restablecer contraseña — ArmRehab</translation>
        </message>
        <message>
            <source>New password for %1. Their failed log-ins are cleared.</source>
            <translation>Nueva contraseña para %1. Se borran sus intentos fallidos.</translation>
        </message>
        <message>
            <source>&amp;Set password</source>
            <translation>&amp;Establecer contraseña</translation>
        </message>
        <message>
            <source>Password of %1 changed.</source>
            <translation>Contraseña de %1 cambiada.</translation>
        </message>
        <message>
            <source>Account %1 reactivated.</source>
            <translation>Cuenta %1 reactivada.</translation>
        </message>
        <message>
            <source>Account %1 deactivated: it can no longer log in.</source>
            <translation>Cuenta %1 desactivada: ya no puede iniciar sesión.</translation>
        </message>
        <message>
            <source>Account %1 unlocked.</source>
            <translation>Cuenta %1 desbloqueada.</translation>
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
        <message>
            <source>Therapist</source>
            <translation>Terapeuta</translation>
        </message>
        <message>
            <source>Side</source>
            <translation>Lateral</translation>
        </message>
        <message>
            <source>Top</source>
            <translation>Superior</translation>
        </message>
        <message>
            <source>Therapist's view: behind the patient, above the treated arm (key 1)</source>
            <translation>Vista del terapeuta: detrás del paciente, por encima del brazo tratado (tecla 1)</translation>
        </message>
        <message>
            <source>Side view, from the treated arm's side (key 2)</source>
            <translation>Vista lateral, desde el lado del brazo tratado (tecla 2)</translation>
        </message>
        <message>
            <source>Top view, the patient at the bottom of the picture (key 3)</source>
            <translation>Vista superior, con el paciente en la parte inferior de la imagen (tecla 3)</translation>
        </message>
        <message>
            <source>Arm: %1 no compensation %2 caution %3 alert &amp;nbsp; %4 reference shoulder and its displacement</source>
            <translation>Brazo: %1 sin compensación %2 precaución %3 alerta &amp;nbsp; %4 hombro de referencia y su desplazamiento</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::AccSixPositionStep</name>
        <message>
            <source>Accelerometer checked: offsets %1, %2, %3 m/s², scales %4, %5, %6.</source>
            <translation>Acelerómetro comprobado: desviaciones %1, %2, %3 m/s², escalas %4, %5, %6.</translation>
        </message>
        <message>
            <source>The accelerometer's %1 axis is off (offset %2 m/s², scale %3): the unit needs service; use another unit.</source>
            <translation>El eje %1 del acelerómetro está desajustado (desviación %2 m/s², escala %3): la unidad necesita revisión; use otra unidad.</translation>
        </message>
        <message>
            <source>Hold still with %1 up… (%2 s)</source>
            <translation>Mantenga quieta la unidad con %1 hacia arriba… (%2 s)</translation>
        </message>
        <message>
            <source>Lay the unit still on each face in turn; still to do: %1.</source>
            <translation>Apoye la unidad quieta sobre cada cara por turno; faltan: %1.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::CalibrationWizard</name>
        <message>
            <source>The unit blinked: is it the one on this body part?</source>
            <translation>La unidad ha parpadeado: ¿es la que está en esta parte del cuerpo?</translation>
        </message>
        <message>
            <source>Choose the two Shimmer3 units and the robot, then blink each unit to check that it sits on the right body part.</source>
            <translation>Elija las dos unidades Shimmer3 y el robot; después haga parpadear cada unidad para comprobar que está en la parte del cuerpo correcta.</translation>
        </message>
        <message>
            <source>The sensors and the robot are connected by the session: nothing to pair here.</source>
            <translation>Los sensores y el robot los conecta la sesión: no hay nada que emparejar aquí.</translation>
        </message>
        <message>
            <source>Units paired before on this workstation are listed first.</source>
            <translation>Las unidades emparejadas antes en este puesto aparecen primero.</translation>
        </message>
        <message>
            <source>Search Bluetooth</source>
            <translation>Buscar por Bluetooth</translation>
        </message>
        <message>
            <source>Serial port:</source>
            <translation>Puerto serie:</translation>
        </message>
        <message>
            <source>Add port</source>
            <translation>Añadir puerto</translation>
        </message>
        <message>
            <source>Upper arm (accelerometer):</source>
            <translation>Brazo (acelerómetro):</translation>
        </message>
        <message>
            <source>Shoulder (MARG):</source>
            <translation>Hombro (MARG):</translation>
        </message>
        <message>
            <source>Blink</source>
            <translation>Parpadear</translation>
        </message>
        <message>
            <source>Blinks the unit's red LED</source>
            <translation>Hace parpadear el LED rojo de la unidad</translation>
        </message>
        <message>
            <source>The blinking unit is on the upper arm</source>
            <translation>La unidad que parpadea está en el brazo</translation>
        </message>
        <message>
            <source>The blinking unit is on the shoulder</source>
            <translation>La unidad que parpadea está en el hombro</translation>
        </message>
        <message>
            <source>Robot (host:port):</source>
            <translation>Robot (host:puerto):</translation>
        </message>
        <message>
            <source>Connect</source>
            <translation>Conectar</translation>
        </message>
        <message>
            <source>Bluetooth: press Search to look for units.</source>
            <translation>Bluetooth: pulse Buscar para localizar unidades.</translation>
        </message>
        <message>
            <source>(choose a unit)</source>
            <translation>(elija una unidad)</translation>
        </message>
        <message>
            <source> — paired before</source>
            <translation> — emparejada antes</translation>
        </message>
        <message>
            <source>Streaming</source>
            <translation>Transmitiendo</translation>
        </message>
        <message>
            <source>Not connected</source>
            <translation>Sin conexión</translation>
        </message>
        <message>
            <source> · battery %1 V</source>
            <translation> · batería %1 V</translation>
        </message>
        <message>
            <source> · firmware %1</source>
            <translation> · firmware %1</translation>
        </message>
        <message>
            <source>No robot: the handle checks are skipped.</source>
            <translation>Sin robot: se omiten las comprobaciones del mango.</translation>
        </message>
        <message>
            <source>The robot answers.</source>
            <translation>El robot responde.</translation>
        </message>
        <message>
            <source>The robot does not answer yet.</source>
            <translation>El robot aún no responde.</translation>
        </message>
        <message>
            <source>Put the shoulder sensor flat on the table and do not touch it until the countdown ends.</source>
            <translation>Deje el sensor del hombro plano sobre la mesa y no lo toque hasta que termine la cuenta atrás.</translation>
        </message>
        <message>
            <source>Stillness:</source>
            <translation>Quietud:</translation>
        </message>
        <message>
            <source>Time left:</source>
            <translation>Tiempo restante:</translation>
        </message>
        <message>
            <source>Measure again</source>
            <translation>Medir de nuevo</translation>
        </message>
        <message>
            <source>Reuse this unit's self-checks of %1 (skips the gyroscope and magnetometer)</source>
            <translation>Reutilizar las autocomprobaciones de esta unidad del %1 (se omiten giroscopio y magnetómetro)</translation>
        </message>
        <message>
            <source>%1 s</source>
            <translation>%1 s</translation>
        </message>
        <message>
            <source>Bias: x %1, y %2, z %3 °/s (± %4 °/s)</source>
            <translation>Sesgo: x %1, y %2, z %3 °/s (± %4 °/s)</translation>
        </message>
        <message>
            <source>The stored self-checks will be used.</source>
            <translation>Se usarán las autocomprobaciones guardadas.</translation>
        </message>
        <message>
            <source>Away from the robot and from metal, turn the shoulder sensor slowly through every orientation.</source>
            <translation>Lejos del robot y de los metales, gire el sensor del hombro despacio por todas las orientaciones.</translation>
        </message>
        <message>
            <source>Each dot is a direction the field has pointed to in the sensor; grey rings are directions still missing. Turn the unit so that its faces point up, down and to every side.</source>
            <translation>Cada punto es una dirección que ha tomado el campo en el sensor; los círculos grises son direcciones que aún faltan. Gire la unidad para que sus caras miren hacia arriba, hacia abajo y a todos los lados.</translation>
        </message>
        <message>
            <source>Directions covered:</source>
            <translation>Direcciones cubiertas:</translation>
        </message>
        <message>
            <source>Start again</source>
            <translation>Empezar de nuevo</translation>
        </message>
        <message>
            <source>Quality: residual %1 % · field %2 µT · %3 readings</source>
            <translation>Calidad: residuo %1 % · campo %2 µT · %3 lecturas</translation>
        </message>
        <message>
            <source>Quality: not enough readings yet.</source>
            <translation>Calidad: aún no hay lecturas suficientes.</translation>
        </message>
        <message>
            <source>Calibration accepted.</source>
            <translation>Calibración aceptada.</translation>
        </message>
        <message>
            <source>Seat the shoulder sensor in the robot's calibration dock and let go: this ties the sensor's Earth frame to the robot.</source>
            <translation>Coloque el sensor del hombro en la base de calibración del robot y suéltelo: así se relaciona el sistema terrestre del sensor con el robot.</translation>
        </message>
        <message>
            <source>Filter drift:</source>
            <translation>Deriva del filtro:</translation>
        </message>
        <message>
            <source>%1 °/s (converged below %2 °/s)</source>
            <translation>%1 °/s (convergido por debajo de %2 °/s)</translation>
        </message>
        <message>
            <source>Strap each sensor as shown; the arrows are the accelerometer's axes.</source>
            <translation>Sujete cada sensor como se muestra; las flechas son los ejes del acelerómetro.</translation>
        </message>
        <message>
            <source>Upper-arm sensor (accelerometer)</source>
            <translation>Sensor del brazo (acelerómetro)</translation>
        </message>
        <message>
            <source>On the lateral side of the upper arm, halfway between the acromion and the elbow, strap snug. Its y axis points up the arm towards the shoulder, z out of the skin.</source>
            <translation>En la cara lateral del brazo, a medio camino entre el acromion y el codo, con la cinta ajustada. Su eje y apunta brazo arriba hacia el hombro; z sale de la piel.</translation>
        </message>
        <message>
            <source>Shoulder sensor (MARG)</source>
            <translation>Sensor del hombro (MARG)</translation>
        </message>
        <message>
            <source>Flat on the acromion with double-sided tape and a strap. Its z axis points up, y forwards; keep phones and metal away.</source>
            <translation>Plano sobre el acromion, con cinta adhesiva de doble cara y una correa. Su eje z apunta hacia arriba, y hacia delante; mantenga alejados teléfonos y metales.</translation>
        </message>
        <message>
            <source>Measure with a tape: upper arm from the lateral acromion to the radial head, forearm from the radial head to the radial styloid.</source>
            <translation>Mida con una cinta: el brazo desde el acromion lateral hasta la cabeza del radio, el antebrazo desde la cabeza del radio hasta la apófisis estiloides del radio.</translation>
        </message>
        <message>
            <source>Upper arm:</source>
            <translation>Brazo:</translation>
        </message>
        <message>
            <source>Forearm:</source>
            <translation>Antebrazo:</translation>
        </message>
        <message>
            <source>Check with the robot (optional)</source>
            <translation>Comprobar con el robot (opcional)</translation>
        </message>
        <message>
            <source>Touch each landmark with the tip of the handle, hold it still and press its button.</source>
            <translation>Toque cada punto de referencia con la punta del mango, manténgalo quieto y pulse su botón.</translation>
        </message>
        <message>
            <source>Acromion</source>
            <translation>Acromion</translation>
        </message>
        <message>
            <source>Radial head</source>
            <translation>Cabeza del radio</translation>
        </message>
        <message>
            <source>Radial styloid</source>
            <translation>Estiloides radial</translation>
        </message>
        <message>
            <source>previous: %1 cm</source>
            <translation>anterior: %1 cm</translation>
        </message>
        <message>
            <source>no previous value</source>
            <translation>sin valor anterior</translation>
        </message>
        <message>
            <source>robot upper arm %1 cm</source>
            <translation>brazo según el robot %1 cm</translation>
        </message>
        <message>
            <source>robot forearm %1 cm</source>
            <translation>antebrazo según el robot %1 cm</translation>
        </message>
        <message>
            <source>Lengths accepted.</source>
            <translation>Longitudes aceptadas.</translation>
        </message>
        <message>
            <source>The patient holds the reference posture still for 3 s: upper arm hanging slightly away from the trunk, elbow at 90°, hand on the handle, thumb up.</source>
            <translation>El paciente mantiene quieta la postura de referencia durante 3 s: brazo colgando algo separado del tronco, codo a 90°, mano en el mango, pulgar hacia arriba.</translation>
        </message>
        <message>
            <source>Support the arm if needed; the countdown starts when every sensor is still.</source>
            <translation>Apoye el brazo si hace falta; la cuenta atrás empieza cuando todos los sensores están quietos.</translation>
        </message>
        <message>
            <source>The patient cannot hold it: another posture, measured with a goniometer</source>
            <translation>El paciente no puede mantenerla: otra postura, medida con goniómetro</translation>
        </message>
        <message>
            <source>Shoulder abduction</source>
            <translation>Abducción de hombro</translation>
        </message>
        <message>
            <source>Shoulder flexion</source>
            <translation>Flexión de hombro</translation>
        </message>
        <message>
            <source>Shoulder rotation</source>
            <translation>Rotación de hombro</translation>
        </message>
        <message>
            <source>Elbow flexion (0 = 90°)</source>
            <translation>Flexión de codo (0 = 90°)</translation>
        </message>
        <message>
            <source>Forearm pronation</source>
            <translation>Pronación del antebrazo</translation>
        </message>
        <message>
            <source>Gravity vs expected: upper arm %1°, shoulder %2°</source>
            <translation>Gravedad frente a la esperada: brazo %1°, hombro %2°</translation>
        </message>
        <message>
            <source>The sensor self-checks are stored with the unit and can be reused for a few days; the dock and the reference pose belong to this session.</source>
            <translation>Las autocomprobaciones de los sensores se guardan con la unidad y pueden reutilizarse durante unos días; la base y la postura de referencia son de esta sesión.</translation>
        </message>
        <message>
            <source>Sensor self-checks</source>
            <translation>Autocomprobaciones de los sensores</translation>
        </message>
        <message>
            <source>reused from %1</source>
            <translation>reutilizadas del %1</translation>
        </message>
        <message>
            <source>Gyroscope bias</source>
            <translation>Sesgo del giroscopio</translation>
        </message>
        <message>
            <source>%1 °/s (± %2)</source>
            <translation>%1 °/s (± %2)</translation>
        </message>
        <message>
            <source>not measured</source>
            <translation>sin medir</translation>
        </message>
        <message>
            <source>Magnetometer</source>
            <translation>Magnetómetro</translation>
        </message>
        <message>
            <source>coverage %1 %, residual %2 %, field %3 µT</source>
            <translation>cobertura %1 %, residuo %2 %, campo %3 µT</translation>
        </message>
        <message>
            <source>not calibrated</source>
            <translation>sin calibrar</translation>
        </message>
        <message>
            <source>Dock</source>
            <translation>Base</translation>
        </message>
        <message>
            <source>%1 s, drift %2 °/s</source>
            <translation>%1 s, deriva %2 °/s</translation>
        </message>
        <message>
            <source>not done</source>
            <translation>sin hacer</translation>
        </message>
        <message>
            <source>Segment lengths</source>
            <translation>Longitudes de los segmentos</translation>
        </message>
        <message>
            <source>upper arm %1 cm, forearm %2 cm</source>
            <translation>brazo %1 cm, antebrazo %2 cm</translation>
        </message>
        <message>
            <source>Reference pose</source>
            <translation>Postura de referencia</translation>
        </message>
        <message>
            <source>gravity vs expected: upper arm %1°, shoulder %2°%3</source>
            <translation>gravedad frente a la esperada: brazo %1°, hombro %2°%3</translation>
        </message>
        <message>
            <source> (goniometer posture)</source>
            <translation> (postura de goniómetro)</translation>
        </message>
        <message>
            <source>The calibration is incomplete: go back to the steps marked with a cross.</source>
            <translation>La calibración está incompleta: vuelva a los pasos marcados con una cruz.</translation>
        </message>
        <message>
            <source>Calibration — not saved: %1</source>
            <translation>Calibración — no guardada: %1</translation>
        </message>
        <message>
            <source>Sensor pairing and calibration</source>
            <translation>Emparejamiento y calibración de sensores</translation>
        </message>
        <message>
            <source>Stop the check</source>
            <translation>Detener la comprobación</translation>
        </message>
        <message>
            <source>Check the accelerometer</source>
            <translation>Comprobar el acelerómetro</translation>
        </message>
        <message>
            <source>Before strapping (optional): upper-arm accelerometer on its six faces</source>
            <translation>Antes de sujetarlo (opcional): acelerómetro del brazo sobre sus seis caras</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::CalibrationWizardLogic</name>
        <message>
            <source>upper-arm sensor</source>
            <translation>sensor del brazo</translation>
        </message>
        <message>
            <source>shoulder sensor</source>
            <translation>sensor del hombro</translation>
        </message>
        <message>
            <source>Pairing</source>
            <translation>Emparejamiento</translation>
        </message>
        <message>
            <source>Gyroscope</source>
            <translation>Giroscopio</translation>
        </message>
        <message>
            <source>Magnetometer</source>
            <translation>Magnetómetro</translation>
        </message>
        <message>
            <source>Dock</source>
            <translation>Base</translation>
        </message>
        <message>
            <source>Placement</source>
            <translation>Colocación</translation>
        </message>
        <message>
            <source>Segment lengths</source>
            <translation>Longitudes de los segmentos</translation>
        </message>
        <message>
            <source>Reference pose</source>
            <translation>Postura de referencia</translation>
        </message>
        <message>
            <source>Summary</source>
            <translation>Resumen</translation>
        </message>
        <message>
            <source>robot</source>
            <translation>robot</translation>
        </message>
        <message>
            <source>The %1 stopped answering: check that it is switched on and in range; the step goes on when it returns.</source>
            <translation>El %1 ha dejado de responder: compruebe que está encendido y al alcance; el paso continúa cuando vuelva.</translation>
        </message>
        <message>
            <source> and the </source>
            <translation> y el </translation>
        </message>
        <message>
            <source>This step has no result yet: wait for it.</source>
            <translation>Este paso aún no tiene resultado: espere.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::CoverageSphereWidget</name>
        <message>
            <source>+z half (from above)</source>
            <translation>Mitad +z (vista desde arriba)</translation>
        </message>
        <message>
            <source>−z half (from below)</source>
            <translation>Mitad −z (vista desde abajo)</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::DockStep</name>
        <message>
            <source>The orientation filter has converged on the dock.</source>
            <translation>El filtro de orientación ha convergido en la base.</translation>
        </message>
        <message>
            <source>Waiting for the filter to settle (drift %1 °/s, at most %2 °/s).</source>
            <translation>Esperando a que el filtro se estabilice (deriva %1 °/s, máximo %2 °/s).</translation>
        </message>
        <message>
            <source>Leave the sensor on the dock…</source>
            <translation>Deje el sensor en la base…</translation>
        </message>
        <message>
            <source>The sensor moved on the dock: seat it in the dock and let go; the dock starts again.</source>
            <translation>El sensor se ha movido en la base: colóquelo en la base y suéltelo; la medida empieza de nuevo.</translation>
        </message>
        <message>
            <source>Seat the shoulder sensor in the robot's dock and let go.</source>
            <translation>Coloque el sensor del hombro en la base del robot y suéltelo.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::GyroBiasStep</name>
        <message>
            <source>Gyroscope bias measured.</source>
            <translation>Sesgo del giroscopio medido.</translation>
        </message>
        <message>
            <source>The gyroscope reads %1 °/s at rest (at most %2 °/s expected): the unit was turning slowly or is faulty. Put it flat on the table and try again.</source>
            <translation>El giroscopio marca %1 °/s en reposo (se esperan como máximo %2 °/s): la unidad giraba lentamente o está averiada. Déjela plana sobre la mesa y vuelva a intentarlo.</translation>
        </message>
        <message>
            <source>Hold still…</source>
            <translation>No se mueva…</translation>
        </message>
        <message>
            <source>The unit moved: put it down and leave it still for %1 s.</source>
            <translation>La unidad se ha movido: déjela apoyada y quieta durante %1 s.</translation>
        </message>
        <message>
            <source>Put the shoulder sensor flat on the table and do not touch it.</source>
            <translation>Deje el sensor del hombro plano sobre la mesa y no lo toque.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::MagCalibrationStep</name>
        <message>
            <source>Too few readings yet (%1 of %2): keep turning the unit.</source>
            <translation>Aún hay pocas lecturas (%1 de %2): siga girando la unidad.</translation>
        </message>
        <message>
            <source>The unit was turned about one axis only: also tilt it forwards, backwards and onto its sides.</source>
            <translation>La unidad solo se ha girado sobre un eje: inclínela también hacia delante, hacia atrás y sobre sus lados.</translation>
        </message>
        <message>
            <source>Too little of the sphere covered (%1 %, at least %2 % needed): point the unit's faces towards the directions still shown in grey.</source>
            <translation>Se ha cubierto muy poco de la esfera (%1 %, se necesita al menos un %2 %): oriente las caras de la unidad hacia las direcciones que siguen en gris.</translation>
        </message>
        <message>
            <source>The readings do not fit one field (residual %1 %, at most %2 %): move away from metal and magnets (robot base, phones, bed) and start again.</source>
            <translation>Las lecturas no corresponden a un único campo (residuo %1 %, máximo %2 %): aléjese de metales e imanes (base del robot, teléfonos, camilla) y empiece de nuevo.</translation>
        </message>
        <message>
            <source>The field strength is %1 µT, not the Earth's %2–%3 µT: a magnet or metal is close; move away from it and start again.</source>
            <translation>La intensidad del campo es %1 µT, no los %2–%3 µT del campo terrestre: hay un imán o un metal cerca; aléjese y empiece de nuevo.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::PairingLogic</name>
        <message>
            <source>No Shimmer3 unit found over Bluetooth: switch the units on, or use a serial port.</source>
            <translation>No se ha encontrado ninguna unidad Shimmer3 por Bluetooth: encienda las unidades o use un puerto serie.</translation>
        </message>
        <message>
            <source>Shimmer3 units found over Bluetooth: %1.</source>
            <translation>Unidades Shimmer3 encontradas por Bluetooth: %1.</translation>
        </message>
        <message>
            <source>No Bluetooth discovery (%1): use the serial ports below (bound /dev/rfcomm* devices or emulators).</source>
            <translation>Sin búsqueda Bluetooth (%1): use los puertos serie de abajo (dispositivos /dev/rfcomm* vinculados o emuladores).</translation>
        </message>
        <message>
            <source>Searching for Shimmer3 units over Bluetooth…</source>
            <translation>Buscando unidades Shimmer3 por Bluetooth…</translation>
        </message>
        <message>
            <source>Choose the unit for the upper arm.</source>
            <translation>Elija la unidad del brazo.</translation>
        </message>
        <message>
            <source>Choose the unit for the shoulder.</source>
            <translation>Elija la unidad del hombro.</translation>
        </message>
        <message>
            <source>The same unit cannot be on the upper arm and on the shoulder: choose two units.</source>
            <translation>La misma unidad no puede estar en el brazo y en el hombro: elija dos unidades.</translation>
        </message>
        <message>
            <source>Robot endpoint: %1</source>
            <translation>Dirección del robot: %1</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::ReferencePoseStep</name>
        <message>
            <source>Hold still…</source>
            <translation>No se mueva…</translation>
        </message>
        <message>
            <source>The patient did not keep still: support the arm in the reference posture, wait until the meter is green and start again.</source>
            <translation>El paciente no se ha quedado quieto: apoye el brazo en la postura de referencia, espere a que el indicador esté en verde y empiece de nuevo.</translation>
        </message>
        <message>
            <source>Bring the arm into the reference posture and keep still.</source>
            <translation>Lleve el brazo a la postura de referencia y no se mueva.</translation>
        </message>
        <message>
            <source>The arm moved: hold still for %1 s.</source>
            <translation>El brazo se ha movido: manténgalo quieto durante %1 s.</translation>
        </message>
        <message>
            <source>upper-arm sensor</source>
            <translation>sensor del brazo</translation>
        </message>
        <message>
            <source>shoulder sensor</source>
            <translation>sensor del hombro</translation>
        </message>
        <message>
            <source>robot</source>
            <translation>robot</translation>
        </message>
        <message>
            <source>No data from the %1 during the hold: check its link and start again.</source>
            <translation>No llegan datos del %1 durante la medida: compruebe su conexión y empiece de nuevo.</translation>
        </message>
        <message>
            <source>The sensors look swapped: the unit paired as upper-arm sensor is on the shoulder. Swap the two units (use the blink test) and start again.</source>
            <translation>Los sensores parecen intercambiados: la unidad asignada al brazo está en el hombro. Intercambie las dos unidades (use la prueba de parpadeo) y empiece de nuevo.</translation>
        </message>
        <message>
            <source>The upper-arm sensor's gravity is %1° from the expected direction (at most %2°): strap it as in the picture, or the arm is not in the reference posture.</source>
            <translation>La gravedad del sensor del brazo está a %1° de la dirección esperada (máximo %2°): sujételo como en la imagen, o el brazo no está en la postura de referencia.</translation>
        </message>
        <message>
            <source>The shoulder sensor's gravity is %1° from the expected direction (at most %2°): place it flat on the acromion as in the picture and sit the patient upright.</source>
            <translation>La gravedad del sensor del hombro está a %1° de la dirección esperada (máximo %2°): colóquelo plano sobre el acromion como en la imagen y siente al paciente erguido.</translation>
        </message>
        <message>
            <source>With these segment lengths the shoulder would be %1 cm above the handle (expected %2–%3 cm): check the lengths and the posture.</source>
            <translation>Con estas longitudes el hombro quedaría %1 cm por encima del mango (se esperan %2–%3 cm): revise las longitudes y la postura.</translation>
        </message>
        <message>
            <source>Reference pose accepted.</source>
            <translation>Postura de referencia aceptada.</translation>
        </message>
    </context>
    <context>
        <name>armrehab::ui::calibration::SegmentLengthStep</name>
        <message>
            <source>No handle position from the robot: check that the robot is connected.</source>
            <translation>El robot no envía la posición del mango: compruebe que el robot está conectado.</translation>
        </message>
        <message>
            <source>The handle moved (%1 mm): hold its tip on the landmark and press again.</source>
            <translation>El mango se ha movido (%1 mm): mantenga la punta sobre el punto de referencia y pulse de nuevo.</translation>
        </message>
        <message>
            <source>The upper-arm length %1 cm is outside %2–%3 cm: measure from the lateral acromion to the radial head.</source>
            <translation>La longitud del brazo, %1 cm, está fuera del intervalo %2–%3 cm: mida desde el acromion lateral hasta la cabeza del radio.</translation>
        </message>
        <message>
            <source>The forearm length %1 cm is outside %2–%3 cm: measure from the radial head to the radial styloid.</source>
            <translation>La longitud del antebrazo, %1 cm, está fuera del intervalo %2–%3 cm: mida desde la cabeza del radio hasta la apófisis estiloides del radio.</translation>
        </message>
        <message>
            <source>The upper-arm length disagrees with the robot by %1 cm (entered %2 cm, robot %3 cm): measure again.</source>
            <translation>La longitud del brazo difiere de la del robot en %1 cm (introducida %2 cm, robot %3 cm): vuelva a medir.</translation>
        </message>
        <message>
            <source>The forearm length disagrees with the robot by %1 cm (entered %2 cm, robot %3 cm): measure again.</source>
            <translation>La longitud del antebrazo difiere de la del robot en %1 cm (introducida %2 cm, robot %3 cm): vuelva a medir.</translation>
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
            <source>PostgreSQL connection of a clinic server, e.g. "host=db port=5432 dbname=armrehab user=ws1" (default: $ARMREHAB_DB_PG, else the embedded SQLite file).</source>
            <translation>Conexión PostgreSQL a un servidor de la clínica, p. ej. "host=db port=5432 dbname=armrehab user=ws1" (predeterminado: $ARMREHAB_DB_PG; si no, el archivo SQLite integrado).</translation>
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