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
    <name>armrehab::ui::AccountForm</name>
    <message>
        <source>e.g. mgarcia</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Repeat password:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::AccountsController</name>
    <message>
        <source>Log &amp;out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Lock screen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Accounts…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End your session; the next user logs in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hide patient data until you enter your password again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create therapist accounts, reset passwords, deactivate accounts</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::AccountsLogic</name>
    <message>
        <source>At least %1 characters, not containing the user name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Too short: %1 of at least %2 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password must not contain the user name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A user name has no spaces.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the person&apos;s full name.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::AppSettings</name>
    <message>
        <source>Choose English or Spanish.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a caution level between %1 and %2 cm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter an alert level between %1 and %2 cm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The alert level must be above the caution level (%1 cm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a share of the movement between %1 and %2 %.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter between %1 and %2 minutes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose where the game is shown.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::CompensationBanner</name>
    <message>
        <source>ALERT: trunk compensation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CAUTION: trunk moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trunk position OK</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder %1 cm from its start position (alert level %2 cm). Ask the patient to sit back and keep the trunk still.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder %1 cm from its start position (caution level %2 cm, therapist-set, not evidence-based for stroke).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder within %1 cm of its start position.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::CompensationLevels</name>
    <message>
        <source>The patient&apos;s compensation levels (caution %1 cm, alert %2 cm) do not fit the workstation&apos;s; using the workstation&apos;s caution %3 cm and alert %4 cm.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::CompensationMapWidget</name>
    <message>
        <source>Target %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compensation map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target %1: alerts %2, cautions %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No compensation events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compensation events per target direction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No compensation events in this trial.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alerts: %1 · Cautions: %2 · darker = more events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 without a target.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::DeviceSessionPlayer</name>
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
    <message>
        <source>Cannot open %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 reconnecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording paused</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::DisplacementChart</name>
    <message>
        <source>Shoulder displacement from the reference position (cm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Caution %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alert %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No data yet: the displacement appears once the arm is calibrated and the trial runs.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::ExportDialog</name>
    <message>
        <source>Export for research</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pseudonymise (no name, record number or date of birth)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudo&amp;nym:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>random if left empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F&amp;rom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;To</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export into folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export to file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Exported %n file(s) to %1.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Left out: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The export failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::ExportDialogLogic</name>
    <message>
        <source>Recorded session %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session of %1 %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All sessions of %1 %2 (record %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CSV tables (trials and movements)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenSim joint angles (.mot)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenSense sensor orientations (.sto)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OpenSim joint centres (.trc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HL7 FHIR R4 bundle (.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion, durations and compensation per trial and per movement, for spreadsheets and statistics.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint angles in degrees over time, named as in OpenSim&apos;s Rajagopal model. Needs the session&apos;s recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orientations of the shoulder and upper-arm sensors as quaternions, with a calibration file for OpenSense. Needs the session&apos;s recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder, elbow and wrist centres in millimetres over time. Needs the session&apos;s recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range-of-motion results as FHIR Observations (LOINC, degrees) for the electronic health record.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose where to save the export.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session&apos;s recording is not available, so only CSV and FHIR can be exported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The first day of the period is after the last one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The destination is a folder; choose a file name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The destination is a file; choose a folder.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::FirstRunDialog</name>
    <message>
        <source>Welcome to ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This database has no accounts yet. Create the administrator: the administrator adds the therapists and can reset their passwords.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Create administrator</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::FirstRunLogic</name>
    <message>
        <source>An administrator already exists: log in instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The administrator could not be created: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::FuglMeyerModel</name>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FMA-UE motor (0–66)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::HistoryLogic</name>
    <message>
        <source>Shoulder abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elbow flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forearm pronation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the patient&apos;s history: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>without trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>with trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unaffected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1, %2
%3: %4 (%n trial(s))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Change since baseline: %1 (MDC %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: %n compensation event(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n alert(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 per movement (%n movement(s))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1: FMA-UE motor %2 / 66</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: fewer than two sessions, no change to show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 → %3, change %4 — %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>beyond the MDC of %1: a real change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within the MDC of %1: not a detectable change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Without trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>MDC95 %1, measured from %n pair(s) of repeated trials of this patient.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>MDC %1, set by the clinic.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MDC %1 (default: too few repeated trials to measure it).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Fugl-Meyer score was not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add Fugl-Meyer score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Fugl-Meyer score on %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit Fugl-Meyer score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete Fugl-Meyer score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last 30 days</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last 3 months</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Custom period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The period starts (%1) after it ends (%2).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::HistoryView</name>
    <message>
        <source>Progress of %1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Progress history: no patient selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: range of motion per session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normative range (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baseline ± MDC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unaffected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Without trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No session in this period.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compensation events per session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cautions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alerts (≥ %1 cm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fugl-Meyer (FMA-UE motor)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FMA-UE motor score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change %1 points since %2 — %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>beyond the MDC of %1 points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within the MDC of %1 points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Fugl-Meyer score yet: add one below.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>One score: add another to see the change.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Joint:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Add score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Store the Fugl-Meyer score for the chosen date (undo with Ctrl+Z)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Delete score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>FMA-UE motor score, 0–66</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date of the assessment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo the last Fugl-Meyer change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo the last undone Fugl-Meyer change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>first session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The start is after the end.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Period:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;From:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;To:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions and scores shown: a recent period, all of them, or the dates chosen</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::JointAnglesChart</name>
    <message>
        <source>Joint angles, last %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No data yet: the angles appear once the arm is calibrated and the trial runs.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::JointNames</name>
    <message>
        <source>Shoulder abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elbow flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forearm pronation</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::LoginDialog</name>
    <message>
        <source>Screen locked — ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log in — ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session of %1 is locked. Enter the password to continue, or log in as another user (this logs %1 out).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log in with your ArmRehab account.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Log-in message</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Log in</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::LoginLogic</name>
    <message>
        <source>This account is locked after %1 failed log-ins. Try again in %2 min, or ask an administrator to unlock it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter your user name and password.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This account is deactivated. Ask an administrator to reactivate it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The user name or password is not correct.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database could not check the log-in: %1</source>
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
        <source> — trunk compensation!</source>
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
    <message>
        <source>Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a session for this patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Logged in: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nobody logged in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a sensor is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Administration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ArmRehab is locked.
Log in to see patients and run sessions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reconnecting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>battery %1 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>loss %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>last sample %1 s ago</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Progress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pa&amp;tient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Print Progress Report…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Progress Report as P&amp;DF…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the progress report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>progress-report.pdf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF documents (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Progress report written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;Research Data…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::PatientBrowser</name>
    <message>
        <source>The patient could not be reactivated: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient could not be deactivated: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::PatientChoices</name>
    <message>
        <source>Female</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Male</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>None</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ambidextrous</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::PatientEditor</name>
    <message>
        <source>record number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>family name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>given name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>date of birth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dominant side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>diagnosis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>onset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>upper arm length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>forearm length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient record could not be opened: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a number in cm, e.g. %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected between %1 and %2 cm, got %3 cm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the clinic&apos;s record number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At most 40 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another patient has this record number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the family name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The date of birth is in the future.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected a date after 1900.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The onset is in the future.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The onset is before the date of birth.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correct the marked fields first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The record could not be saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>caution level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>alert level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>alert share of a movement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a number in %, e.g. %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected between %1 and %2 %, got %3 %.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The alert level must be above the caution level (%1 cm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The alert level must be above the workstation&apos;s caution level (%1 cm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The caution level must be below the workstation&apos;s alert level (%1 cm).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::PatientEditorWidget</name>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. ischaemic stroke, left MCA</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cm (%1–%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>acromion to elbow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>elbow to wrist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Record number:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Family name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Given name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date of &amp;birth:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Se&amp;x:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Affected side:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Dominant side:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>D&amp;iagnosis:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Onset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper ar&amp;m length:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forearm leng&amp;th:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Notes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;do</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the patient record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the patient record (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1, %2 — record %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter at least the record number and the family name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correct the marked fields to save.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>% (%1–%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trunk-compensation levels (empty: the workstation&apos;s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Caution level:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A&amp;lert level:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alert when abo&amp;ve it for:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>workstation: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>workstation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions of this patient use: caution %1 cm (%2), alert %3 cm (%4) for more than %5 % of a movement (%6). The caution tier is not evidence-based for stroke.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::PatientFilterProxy</name>
    <message>
        <source>Record no.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Family name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Given name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (inactive)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::PatientListWidget</name>
    <message>
        <source>Search record number or name (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Any affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create a patient record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Find patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search the patient list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patients yet. Create the first record to start a session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create the first patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patient matches the filter.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patient matches “%1”. Check the spelling, or create a new patient (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active patients filter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inactive patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Deactivate patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No active patient. Choose “Inactive patients” or “All patients” to see the others.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reactivate patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hide the patient from the active list; the record and history stay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the patient in the active list again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was deactivated: the record and its sessions are kept. Find it under “Inactive patients”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is active again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients shown: %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::ReportRenderer</name>
    <message>
        <source>Progress report — %1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>female</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>male</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(%1 years)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Diagnosis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Period</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Generated on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Progress report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials (restrained)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compensation events (alerts)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max. shoulder displacement (cm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No session in this period.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (other arm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion per session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whole-trial range of each joint, mean of the session&apos;s trials. Blue: without trunk restraint; orange (dashed): with trunk restraint; grey (dotted): the unaffected arm. Green band: normative range for the patient&apos;s age group; violet band: baseline ± minimal detectable change (MDC).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No ROM recorded for this joint in the period.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: baseline %2°, latest %3°, change %4° — %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>beyond the MDC (%1°): a real change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within the MDC (%1°): not a detectable change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Without restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Normative range %1° (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change against baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The minimal detectable change (MDC) is the smallest change larger than the measurement error: a change at least as large as the MDC is a real change; a smaller one may be noise. The baseline is the first session of the period with that kind of trial.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>without restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>with restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>real change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within MDC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fewer than two sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Latest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MDC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assessment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MDC95 %1° from %2 pairs of repeated trials (1.96 × RMS difference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MDC %1° set by the clinic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MDC %1° by default (too few repeated trials to measure it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trunk compensation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left: events per session (dark: alerts, ≥ %1 cm shoulder displacement). Right: affected-side events per target direction (T1 = right, counter-clockwise, seen from above): %2 alerts, %3 cautions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 without a target.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fugl-Meyer assessment (FMA-UE motor, 0–66)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Fugl-Meyer score in this period.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From %1 to %2 points (%3) — %4. Severity: mild ≥ 54, moderate 35–53, severe &lt; 35.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>beyond the MDC of %1 points: a real change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>within the MDC of %1 points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fewer than two scores in the period: no change to show. Severity: mild ≥ 54, moderate 35–53, severe &lt; 35.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist&apos;s notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record %1 · %2 to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Progress report — %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::RomChart</name>
    <message>
        <source>Range of motion so far (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous session (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No previous session for this patient: nothing to compare with yet.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::RouletteWidget</name>
    <message>
        <source>Roulette game</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Get ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bring the wrench to the centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reach for the lit box</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold still to pick it up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bring the box to the centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Great, that was quick!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Halfway there, keep going!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Just one more box!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial complete. Great work!</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused. Rest a moment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The trial has stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for the exercise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Score: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Boxes: %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Score: %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sit back: keep your back against the chair</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::RouletteWindow</name>
    <message>
        <source>ArmRehab: roulette</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::SessionHistoryDisplay</name>
    <message>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max. shoulder displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Compensation events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::SessionHistoryWidget</name>
    <message>
        <source>Sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the results of the selected session (Enter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient to see their sessions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No sessions yet for this patient.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::SessionPage</name>
    <message>
        <source>Abort the session?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The trial in progress is stored as aborted; everything recorded so far is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording to replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 with trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a patient in the patient list first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the recording to replay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session could not go on: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>still</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movement %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No patient chosen yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;ource</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Virtual patient (simulation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay a recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paired sensors and robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Playback &amp;speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stillness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulating the virtual patient for the game&apos;s targets.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening the recording.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration 1/2: sensor on the dock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave the shoulder sensor on the robot&apos;s dock and do not touch it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration: sensor to the shoulder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Strap the shoulder sensor on the patient&apos;s shoulder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration 2/2: reference pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient holds the reference posture still: upper arm hanging, elbow at 90°, hand on the handle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ready for trial %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With trunk restraint. Press Start trial (F5) when the patient is ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Without trunk restraint. Press Start trial (F5) when the patient is ready.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Space pauses, Esc aborts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Press Space to resume.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Analysing trial %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reconstructing the recording at full accuracy.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next trial: F6. End the session: Ctrl+E.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last trial done. F6 ends the session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session finished</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The results are stored in the patient&apos;s history.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session aborted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Everything recorded until the abort is kept; the trial is marked aborted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start trial (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause (Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next trial (F6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done (F6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>End session (Ctrl+E)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Abort (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Start Trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pause / Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Next Trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Abort Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;End Session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Robot (host:port)</source>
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
        <source>robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No remembered pairing on this workstation: the calibration wizard starts with the pairing (Bluetooth units and serial ports).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remembered pairing (offered first in the calibration wizard): %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow the calibration wizard: pair the sensors and the robot, then the self-checks, the dock, the placement, the lengths and the reference pose.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Follow the calibration wizard: the virtual patient does what each step asks.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::SessionRunner</name>
    <message>
        <source>expected at least one trial, got none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>log in before starting a session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>choose a patient before starting a session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a playback speed &gt; 0, got %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no folder for the session&apos;s recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot open the recording %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the virtual patient could not be simulated: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the source has no session facts (meta.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot record the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recording stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot store the session: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the roulette cannot be set up: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot store trial %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check the unit&apos;s configuration, then start a new session: this recording cannot be analysed as it is.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper-arm sensor: the accelerometer reads about 1 at rest instead of 9.81 m/s² — it streams in g, not m/s².</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder sensor: the accelerometer reads about 1 at rest instead of 9.81 m/s² — it streams in g, not m/s².</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder sensor: the gyroscope reads rates no arm can reach — it streams in degrees per second, not rad/s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder sensor: the magnetometer does not read an Earth field of 20–70 µT — it streams in gauss or nT, not µT.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper-arm sensor: the accelerometer at rest does not read gravity. Check that the unit is strapped firmly and working.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder sensor: the accelerometer at rest does not read gravity. Check that the unit is strapped firmly and working.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder sensor: the magnetic field is outside the Earth&apos;s range (20–70 µT). Move magnets, phones and metal away from the sensor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the nominal session facts could not be computed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>virtual patient (shoulder)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no calibration is running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the calibration is not complete: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write the session&apos;s meta.json: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration is used but could not be stored: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::SessionSummaryDialog</name>
    <message>
        <source>Session summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no results were stored for this trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 (aborted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This session has no trials.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Research formats: CSV, OpenSim (.mot, .sto, .trc), HL7 FHIR</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A therapist-set tier below the alert; not evidence-based for stroke.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> % of the movement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play a sound on alerts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show a cue to the patient in the game</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Second monitor when attached, otherwise a tab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Always a tab of the main window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Monitor %1: %2 (%3 × %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>General</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>La&amp;nguage:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Lock the screen after:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trunk compensation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Caution at shoulder displacement:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Alert at shoulder displacement:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Alert when above it for &amp;more than:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feedback and game</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the &amp;game on:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Monitor %1 (not attached)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The new language applies as soon as the settings are saved.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Defaults: alert above 10 cm for more than 20 % of a movement (Passon 2020). They apply to every patient whose record does not set levels of their own.</source>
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
    <name>armrehab::ui::TrialSummaryWidget</name>
    <message>
        <source>Shoulder abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elbow flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forearm pronation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 — with trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial %1 — without trunk restraint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Joint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Range of motion (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min … max (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder moved (cm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elbow ROM (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Abduction ROM (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No results for this trial: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 movements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shoulder moved up to %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped early (aborted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not observed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No trunk compensation in this trial.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Trunk compensation: %n event(s).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Flexion ROM (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rotation ROM (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pronation ROM (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not observed in this movement: a sensor was missing or its readings were left out.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::UserAdminModel</name>
    <message>
        <source>Only an administrator can manage accounts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The change could not be saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The user name &apos;%1&apos; is taken.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select an account first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You cannot deactivate your own account.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Administrator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deactivated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Locked until %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Role</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::UserManagementDialog</name>
    <message>
        <source>Accounts — ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accounts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New therapist…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create a therapist account (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset password…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Deactivate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Un&amp;lock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;activate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New therapist — ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The therapist logs in with this user name and password; tell them the password in person.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Create account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Account %1 created.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select an account first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset password — ArmRehab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New password for %1. Their failed log-ins are cleared.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Set password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password of %1 changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Account %1 reactivated.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Account %1 deactivated: it can no longer log in.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Account %1 unlocked.</source>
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
    <message>
        <source>Therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Therapist&apos;s view: behind the patient, above the treated arm (key 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side view, from the treated arm&apos;s side (key 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top view, the patient at the bottom of the picture (key 3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arm: %1 no compensation %2 caution %3 alert &amp;nbsp; %4 reference shoulder and its displacement</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::AccSixPositionStep</name>
    <message>
        <source>Accelerometer checked: offsets %1, %2, %3 m/s², scales %4, %5, %6.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The accelerometer&apos;s %1 axis is off (offset %2 m/s², scale %3): the unit needs service; use another unit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold still with %1 up… (%2 s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lay the unit still on each face in turn; still to do: %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::CalibrationWizard</name>
    <message>
        <source>The unit blinked: is it the one on this body part?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the two Shimmer3 units and the robot, then blink each unit to check that it sits on the right body part.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensors and the robot are connected by the session: nothing to pair here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Units paired before on this workstation are listed first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search Bluetooth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial port:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper arm (accelerometer):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder (MARG):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Blink</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Blinks the unit&apos;s red LED</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The blinking unit is on the upper arm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The blinking unit is on the shoulder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot (host:port):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bluetooth: press Search to look for units.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(choose a unit)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> — paired before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · battery %1 V</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · firmware %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot: the handle checks are skipped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot answers.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot does not answer yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put the shoulder sensor flat on the table and do not touch it until the countdown ends.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stillness:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time left:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reuse this unit&apos;s self-checks of %1 (skips the gyroscope and magnetometer)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bias: x %1, y %2, z %3 °/s (± %4 °/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The stored self-checks will be used.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Away from the robot and from metal, turn the shoulder sensor slowly through every orientation.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each dot is a direction the field has pointed to in the sensor; grey rings are directions still missing. Turn the unit so that its faces point up, down and to every side.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Directions covered:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quality: residual %1 % · field %2 µT · %3 readings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quality: not enough readings yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration accepted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seat the shoulder sensor in the robot&apos;s calibration dock and let go: this ties the sensor&apos;s Earth frame to the robot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter drift:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 °/s (converged below %2 °/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Strap each sensor as shown; the arrows are the accelerometer&apos;s axes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper-arm sensor (accelerometer)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On the lateral side of the upper arm, halfway between the acromion and the elbow, strap snug. Its y axis points up the arm towards the shoulder, z out of the skin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder sensor (MARG)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat on the acromion with double-sided tape and a strap. Its z axis points up, y forwards; keep phones and metal away.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure with a tape: upper arm from the lateral acromion to the radial head, forearm from the radial head to the radial styloid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Upper arm:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forearm:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check with the robot (optional)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Touch each landmark with the tip of the handle, hold it still and press its button.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Acromion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Radial head</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Radial styloid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>previous: %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no previous value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot upper arm %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot forearm %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lengths accepted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient holds the reference posture still for 3 s: upper arm hanging slightly away from the trunk, elbow at 90°, hand on the handle, thumb up.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Support the arm if needed; the countdown starts when every sensor is still.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient cannot hold it: another posture, measured with a goniometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder abduction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder flexion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shoulder rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Elbow flexion (0 = 90°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Forearm pronation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gravity vs expected: upper arm %1°, shoulder %2°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor self-checks are stored with the unit and can be reused for a few days; the dock and the reference pose belong to this session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor self-checks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reused from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gyroscope bias</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 °/s (± %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>coverage %1 %, residual %2 %, field %3 µT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not calibrated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s, drift %2 °/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segment lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>upper arm %1 cm, forearm %2 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>gravity vs expected: upper arm %1°, shoulder %2°%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (goniometer posture)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The calibration is incomplete: go back to the steps marked with a cross.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration — not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sensor pairing and calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check the accelerometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Before strapping (optional): upper-arm accelerometer on its six faces</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::CalibrationWizardLogic</name>
    <message>
        <source>upper-arm sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shoulder sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pairing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gyroscope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Magnetometer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Segment lengths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 stopped answering: check that it is switched on and in range; the step goes on when it returns.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> and the </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This step has no result yet: wait for it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::CoverageSphereWidget</name>
    <message>
        <source>+z half (from above)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>−z half (from below)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::DockStep</name>
    <message>
        <source>The orientation filter has converged on the dock.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting for the filter to settle (drift %1 °/s, at most %2 °/s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Leave the sensor on the dock…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor moved on the dock: seat it in the dock and let go; the dock starts again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seat the shoulder sensor in the robot&apos;s dock and let go.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::GyroBiasStep</name>
    <message>
        <source>Gyroscope bias measured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The gyroscope reads %1 °/s at rest (at most %2 °/s expected): the unit was turning slowly or is faulty. Put it flat on the table and try again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold still…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The unit moved: put it down and leave it still for %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Put the shoulder sensor flat on the table and do not touch it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::MagCalibrationStep</name>
    <message>
        <source>Too few readings yet (%1 of %2): keep turning the unit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The unit was turned about one axis only: also tilt it forwards, backwards and onto its sides.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Too little of the sphere covered (%1 %, at least %2 % needed): point the unit&apos;s faces towards the directions still shown in grey.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The readings do not fit one field (residual %1 %, at most %2 %): move away from metal and magnets (robot base, phones, bed) and start again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The field strength is %1 µT, not the Earth&apos;s %2–%3 µT: a magnet or metal is close; move away from it and start again.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::PairingLogic</name>
    <message>
        <source>No Shimmer3 unit found over Bluetooth: switch the units on, or use a serial port.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shimmer3 units found over Bluetooth: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Bluetooth discovery (%1): use the serial ports below (bound /dev/rfcomm* devices or emulators).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Searching for Shimmer3 units over Bluetooth…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the unit for the upper arm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the unit for the shoulder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The same unit cannot be on the upper arm and on the shoulder: choose two units.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot endpoint: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::ReferencePoseStep</name>
    <message>
        <source>Hold still…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The patient did not keep still: support the arm in the reference posture, wait until the meter is green and start again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bring the arm into the reference posture and keep still.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The arm moved: hold still for %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>upper-arm sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shoulder sensor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No data from the %1 during the hold: check its link and start again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensors look swapped: the unit paired as upper-arm sensor is on the shoulder. Swap the two units (use the blink test) and start again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The upper-arm sensor&apos;s gravity is %1° from the expected direction (at most %2°): strap it as in the picture, or the arm is not in the reference posture.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The shoulder sensor&apos;s gravity is %1° from the expected direction (at most %2°): place it flat on the acromion as in the picture and sit the patient upright.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>With these segment lengths the shoulder would be %1 cm above the handle (expected %2–%3 cm): check the lengths and the posture.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reference pose accepted.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>armrehab::ui::calibration::SegmentLengthStep</name>
    <message>
        <source>No handle position from the robot: check that the robot is connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The handle moved (%1 mm): hold its tip on the landmark and press again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The upper-arm length %1 cm is outside %2–%3 cm: measure from the lateral acromion to the radial head.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The forearm length %1 cm is outside %2–%3 cm: measure from the radial head to the radial styloid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The upper-arm length disagrees with the robot by %1 cm (entered %2 cm, robot %3 cm): measure again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The forearm length disagrees with the robot by %1 cm (entered %2 cm, robot %3 cm): measure again.</source>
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
