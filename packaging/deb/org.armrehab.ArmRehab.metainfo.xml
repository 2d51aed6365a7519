<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata (https://www.freedesktop.org/software/appstream/docs/). -->
<component type="desktop-application">
  <id>org.armrehab.ArmRehab</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>ArmRehab</name>
  <summary>Robot-aided upper-limb rehabilitation with live arm reconstruction</summary>
  <summary xml:lang="es">Rehabilitación del miembro superior asistida por robot, con reconstrucción del brazo en vivo</summary>
  <description>
    <p>
      ArmRehab is a clinician-facing application for robot-aided upper-limb
      rehabilitation after stroke. The patient holds the handle of a planar
      robot and plays a reaching game; two wearable inertial sensors let
      ArmRehab reconstruct the whole arm live: five joint angles and the
      shoulder's position and orientation.
    </p>
    <p xml:lang="es">
      ArmRehab es una aplicación para terapeutas en la rehabilitación del
      miembro superior asistida por robot tras un ictus. El paciente sujeta
      el mango de un robot plano y juega a un juego de alcance; dos sensores
      inerciales permiten reconstruir el brazo completo en vivo.
    </p>
    <ul>
      <li>Patient records, therapists and an audit log</li>
      <li>Sensor pairing and a guided calibration wizard</li>
      <li>Live 3D view of the arm and trunk-compensation alerts</li>
      <li>Range-of-motion history, printed progress reports and research exports</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.armrehab.ArmRehab.desktop</launchable>
  <provides>
    <binary>armrehab</binary>
    <binary>armrehab-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <url type="homepage">https://armrehab.invalid</url>
  <developer_name>ArmRehab maintainers</developer_name>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-16"/>
  </releases>
</component>
