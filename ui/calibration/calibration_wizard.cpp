// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/calibration/calibration_wizard.h"

#include "db/repository.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QImageReader>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPaintEvent>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <QWizardPage>

#include <cmath>
#include <numbers>

namespace armrehab::ui::calibration {
namespace {

using devices::ShimmerRole;

QLabel* wrapLabel(QWidget* parent = nullptr) {
    auto* l = new QLabel(parent);
    l->setWordWrap(true);
    return l;
}

/// Stillness meter: 100 % = perfectly still, the bar turns green below the threshold.
void showStillness(QProgressBar* bar, double level) {
    const int v = static_cast<int>(std::lround(100.0 * std::clamp(1.0 - level / 3.0, 0.0, 1.0)));
    bar->setValue(v);
    bar->setStyleSheet(level <= 1.0 ? QStringLiteral("QProgressBar::chunk { background: #2e7d32; }")
                                    : QStringLiteral("QProgressBar::chunk { background: #c62828; }"));
}

QString statusStyle(bool ok) {
    return ok ? QStringLiteral("color: #2e7d32; font-weight: bold;") : QStringLiteral("color: #c62828; font-weight: bold;");
}

/// The stillness meter and the countdown of a step that needs the sensors
/// held still (gyroscope bias, reference pose): one form of two rows.
struct StillnessCountdown {
    QLabel* stillLabel = new QLabel;
    QProgressBar* still = new QProgressBar;
    QLabel* countLabel = new QLabel;
    QLabel* count = new QLabel;

    void addTo(QBoxLayout* body) {
        still->setTextVisible(false);
        count->setStyleSheet(QStringLiteral("font-size: 20pt; font-weight: bold;"));
        auto* form = new QFormLayout;
        form->addRow(stillLabel, still);
        form->addRow(countLabel, count);
        body->addLayout(form);
    }
    void retranslate() {
        stillLabel->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Stillness:"));
        countLabel->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Time left:"));
    }
    void show(double stillnessLevel, double remainingS) {
        showStillness(still, stillnessLevel);
        count->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "%1 s").arg(QLocale().toString(remainingS, 'f', 1)));
    }
};

/// Base page: refreshes from the logic on every change; a line for link problems.
class StepPage : public QWizardPage {
public:
    StepPage(CalibrationWizardLogic& logic, WizardStep step) : m_logic(logic), m_step(step) {
        auto* outer = new QVBoxLayout(this);
        m_body = new QVBoxLayout;
        outer->addLayout(m_body, 1);
        m_link = wrapLabel();
        m_link->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
        m_link->hide();
        outer->addWidget(m_link);
        connect(&logic, &CalibrationWizardLogic::changed, this, [this] {
            if (m_logic.step() != m_step && m_step != WizardStep::Pairing) return;
            m_link->setText(m_logic.linkProblem());
            m_link->setVisible(!m_logic.linkProblem().isEmpty());
            refresh();
            emit completeChanged();
        });
    }
    void initializePage() override {
        m_logic.setStep(m_step);
        retranslate();
        refresh();
    }
    bool isComplete() const override { return m_logic.step() != m_step || m_logic.canAdvance(); }
    virtual void refresh() {}
    virtual void retranslate() { setTitle(stepTitle(m_step)); }

protected:
    void changeEvent(QEvent* e) override {
        if (e->type() == QEvent::LanguageChange) {
            // Messages are kept untranslated by the logic: read them again.
            m_link->setText(m_logic.linkProblem());
            retranslate();
            refresh();
        }
        QWizardPage::changeEvent(e);
    }
    CalibrationWizardLogic& m_logic;
    WizardStep m_step;
    QVBoxLayout* m_body;
    QLabel* m_link;
};

// --- 1. Pairing ---------------------------------------------------------------------
class PairingPage : public StepPage {
public:
    PairingPage(CalibrationWizardLogic& logic, PairingLogic* pairing)
        : StepPage(logic, WizardStep::Pairing), m_pairing(pairing) {
        m_intro = wrapLabel();
        m_body->addWidget(m_intro);
        if (!m_pairing) return;
        m_bt = wrapLabel();
        m_search = new QPushButton;
        auto* btRow = new QHBoxLayout;
        btRow->addWidget(m_bt, 1);
        btRow->addWidget(m_search);
        m_body->addLayout(btRow);
        auto* portRow = new QHBoxLayout;
        m_port = new QLineEdit;
        m_port->setPlaceholderText(QStringLiteral("/dev/rfcomm0"));
        m_addPort = new QPushButton;
        m_portLabel = new QLabel;
        portRow->addWidget(m_portLabel);
        portRow->addWidget(m_port, 1);
        portRow->addWidget(m_addPort);
        m_body->addLayout(portRow);

        auto* grid = new QGridLayout;
        for (int i = 0; i < 2; ++i) {
            m_roleLabel[i] = new QLabel;
            m_unit[i] = new QComboBox;
            m_unit[i]->setMinimumContentsLength(24);
            m_state[i] = new QLabel;
            m_blink[i] = new QPushButton;
            m_confirm[i] = new QCheckBox;
            grid->addWidget(m_roleLabel[i], i * 2, 0);
            grid->addWidget(m_unit[i], i * 2, 1);
            grid->addWidget(m_blink[i], i * 2, 2);
            grid->addWidget(m_state[i], i * 2 + 1, 1);
            grid->addWidget(m_confirm[i], i * 2 + 1, 2);
            const ShimmerRole role = i == 0 ? ShimmerRole::UpperArm : ShimmerRole::Shoulder;
            connect(m_unit[i], &QComboBox::activated, this, [this, i, role] {
                m_pairing->assign(role, m_unit[i]->currentData().toString());
            });
            connect(m_blink[i], &QPushButton::clicked, this, [this, role] { m_pairing->blink(role); });
            connect(m_confirm[i], &QCheckBox::toggled, this, [this, role](bool on) { m_pairing->confirmBlink(role, on); });
        }
        m_robotLabel = new QLabel;
        m_robot = new QLineEdit;
        m_robot->setPlaceholderText(QStringLiteral("localhost:47800"));
        m_robotState = new QLabel;
        grid->addWidget(m_robotLabel, 4, 0);
        grid->addWidget(m_robot, 4, 1);
        grid->addWidget(m_robotState, 5, 1);
        m_connect = new QPushButton;
        grid->addWidget(m_connect, 4, 2);
        grid->setColumnStretch(1, 1);
        m_body->addLayout(grid);
        m_problems = wrapLabel();
        m_problems->setStyleSheet(QStringLiteral("color: #c62828;"));
        m_body->addWidget(m_problems);
        m_body->addStretch(1);
        connect(m_search, &QPushButton::clicked, this, [this] { m_pairing->startDiscovery(); });
        connect(m_addPort, &QPushButton::clicked, this, [this] {
            m_pairing->addSerialPath(m_port->text().trimmed());
            m_port->clear();
        });
        connect(m_robot, &QLineEdit::editingFinished, this, [this] { m_pairing->setRobotEndpoint(m_robot->text()); });
        connect(m_connect, &QPushButton::clicked, this, [this] {
            m_pairing->setRobotEndpoint(m_robot->text());
            m_pairing->connectDevices();
        });
        connect(m_pairing, &PairingLogic::changed, this, [this] {
            refresh();
            emit completeChanged();
        });
        connect(m_pairing, &PairingLogic::blinkFinished, this, [this](ShimmerRole role, bool ok, const QString& msg) {
            const int i = role == ShimmerRole::UpperArm ? 0 : 1;
            m_blinkResult[i] = ok ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The unit blinked: is it the one on this body part?") : msg;
            refresh();
        });
    }
    bool isComplete() const override { return !m_pairing || m_pairing->complete(); }
    bool validatePage() override {
        if (m_pairing) m_pairing->remember();
        return true;
    }
    void retranslate() override {
        StepPage::retranslate();
        setSubTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Choose the two Shimmer3 units and the robot, then blink each unit to check that it sits on the "
                       "right body part."));
        if (!m_pairing) {
            m_intro->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The sensors and the robot are connected by the session: nothing to pair here."));
            return;
        }
        m_intro->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Units paired before on this workstation are listed first."));
        m_search->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Search Bluetooth"));
        m_portLabel->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Serial port:"));
        m_addPort->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Add port"));
        m_roleLabel[0]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Upper arm (accelerometer):"));
        m_roleLabel[1]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Shoulder (MARG):"));
        for (int i = 0; i < 2; ++i) {
            m_blink[i]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Blink"));
            m_blink[i]->setToolTip(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Blinks the unit's red LED"));
        }
        m_confirm[0]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The blinking unit is on the upper arm"));
        m_confirm[1]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The blinking unit is on the shoulder"));
        m_robotLabel->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Robot (host:port):"));
        m_connect->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Connect"));
    }
    void refresh() override {
        if (!m_pairing) return;
        m_bt->setText(m_pairing->bluetoothMessage().isEmpty()
                          ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Bluetooth: press Search to look for units.")
                          : m_pairing->bluetoothMessage());
        m_search->setEnabled(!m_pairing->discovering());
        for (int i = 0; i < 2; ++i) {
            const ShimmerRole role = i == 0 ? ShimmerRole::UpperArm : ShimmerRole::Shoulder;
            const QSignalBlocker block(m_unit[i]);
            m_unit[i]->clear();
            m_unit[i]->addItem(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "(choose a unit)"), QString());
            for (const auto& c : m_pairing->candidates()) {
                QString text = c.label;
                if (c.remembered) text += QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", " — paired before");
                m_unit[i]->addItem(text, c.address);
            }
            const int at = m_unit[i]->findData(m_pairing->assigned(role));
            m_unit[i]->setCurrentIndex(std::max(0, at));
            const bool up = m_pairing->streaming(role);
            QString state = up ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Streaming") : QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Not connected");
            if (const double mv = m_pairing->batteryMilliVolt(role); mv > 0)
                state += QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", " · battery %1 V").arg(QLocale().toString(mv / 1000.0, 'f', 2));
            if (const QString fw = m_pairing->firmware(role); !fw.isEmpty()) state += QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", " · firmware %1").arg(fw);
            if (!m_blinkResult[i].isEmpty()) state += QStringLiteral("\n") + m_blinkResult[i];
            m_state[i]->setText(state);
            m_state[i]->setStyleSheet(statusStyle(up));
            m_blink[i]->setEnabled(up);
            const QSignalBlocker b2(m_confirm[i]);
            m_confirm[i]->setChecked(m_pairing->blinkConfirmed(role));
            m_confirm[i]->setEnabled(up);
        }
        if (m_robot->text() != m_pairing->robotEndpoint() && !m_robot->hasFocus()) m_robot->setText(m_pairing->robotEndpoint());
        if (m_pairing->robotEndpoint().isEmpty()) {
            m_robotState->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "No robot: the handle checks are skipped."));
            m_robotState->setStyleSheet({});
        } else {
            const bool ok = m_pairing->robotAnswers();
            m_robotState->setText(ok ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The robot answers.") : QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The robot does not answer yet."));
            m_robotState->setStyleSheet(statusStyle(ok));
        }
        m_problems->setText(m_pairing->problems().join(QLatin1Char('\n')));
    }

private:
    PairingLogic* m_pairing;
    QLabel* m_intro;
    QLabel *m_bt = nullptr, *m_portLabel = nullptr, *m_robotLabel = nullptr, *m_robotState = nullptr, *m_problems = nullptr;
    QPushButton *m_search = nullptr, *m_addPort = nullptr, *m_connect = nullptr;
    QLineEdit *m_port = nullptr, *m_robot = nullptr;
    std::array<QLabel*, 2> m_roleLabel{}, m_state{};
    std::array<QComboBox*, 2> m_unit{};
    std::array<QPushButton*, 2> m_blink{};
    std::array<QCheckBox*, 2> m_confirm{};
    std::array<QString, 2> m_blinkResult;
};

// --- 2a. Gyroscope ---------------------------------------------------------------------
class GyroPage : public StepPage {
public:
    explicit GyroPage(CalibrationWizardLogic& logic) : StepPage(logic, WizardStep::GyroBias) {
        m_reuse = new QCheckBox;
        m_body->addWidget(m_reuse);
        m_stillness.addTo(m_body);
        m_message = wrapLabel();
        m_result = wrapLabel();
        m_body->addWidget(m_message);
        m_body->addWidget(m_result);
        m_restart = new QPushButton;
        m_body->addWidget(m_restart, 0, Qt::AlignLeft);
        m_body->addStretch(1);
        connect(m_restart, &QPushButton::clicked, this, [this] { m_logic.restartStep(); });
        connect(m_reuse, &QCheckBox::toggled, this, [this](bool on) { m_logic.useStoredSelfChecks(on); });
    }
    void retranslate() override {
        StepPage::retranslate();
        setSubTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Put the shoulder sensor flat on the table and do not touch it until the countdown ends."));
        m_stillness.retranslate();
        m_restart->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Measure again"));
    }
    void refresh() override {
        const auto& g = m_logic.gyro();
        const auto stored = m_logic.storedSelfChecksDate();
        m_reuse->setVisible(stored.has_value());
        if (stored)
            m_reuse->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Reuse this unit's self-checks of %1 (skips the gyroscope and magnetometer)")
                                 .arg(QLocale().toString(stored->toLocalTime(), QLocale::ShortFormat)));
        {
            const QSignalBlocker b(m_reuse);
            m_reuse->setChecked(m_logic.usingStoredSelfChecks());
        }
        m_stillness.show(g.stillnessLevel(), g.remainingS());
        m_message->setText(g.message());
        if (g.status() == GyroBiasStep::Status::Done) {
            const Eigen::Vector3d b = g.biasRadPerS() * 180.0 / std::numbers::pi;
            m_result->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Bias: x %1, y %2, z %3 °/s (± %4 °/s)")
                                  .arg(QLocale().toString(b.x(), 'f', 3))
                                  .arg(QLocale().toString(b.y(), 'f', 3))
                                  .arg(QLocale().toString(b.z(), 'f', 3))
                                  .arg(QLocale().toString(g.biasStdErrRadPerS() * 180.0 / std::numbers::pi, 'f', 4)));
            m_result->setStyleSheet(statusStyle(true));
        } else {
            m_result->setText(m_logic.usingStoredSelfChecks() ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The stored self-checks will be used.") : QString());
            m_result->setStyleSheet({});
        }
    }

private:
    QCheckBox* m_reuse;
    StillnessCountdown m_stillness;
    QLabel *m_message, *m_result;
    QPushButton* m_restart;
};

// --- 2b. Magnetometer ---------------------------------------------------------------------
class MagPage : public StepPage {
public:
    explicit MagPage(CalibrationWizardLogic& logic) : StepPage(logic, WizardStep::MagCalibration) {
        auto* row = new QHBoxLayout;
        m_sphere = new CoverageSphereWidget;
        row->addWidget(m_sphere, 1);
        auto* side = new QVBoxLayout;
        m_instructions = wrapLabel();
        m_coverageLabel = new QLabel;
        m_coverage = new QProgressBar;
        m_quality = wrapLabel();
        m_message = wrapLabel();
        side->addWidget(m_instructions);
        side->addWidget(m_coverageLabel);
        side->addWidget(m_coverage);
        side->addWidget(m_quality);
        side->addWidget(m_message);
        m_restart = new QPushButton;
        side->addWidget(m_restart, 0, Qt::AlignLeft);
        side->addStretch(1);
        row->addLayout(side, 1);
        m_body->addLayout(row, 1);
        connect(m_restart, &QPushButton::clicked, this, [this] { m_logic.restartStep(); });
    }
    void retranslate() override {
        StepPage::retranslate();
        setSubTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Away from the robot and from metal, turn the shoulder sensor slowly through every orientation."));
        m_instructions->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Each dot is a direction the field has pointed to in the sensor; grey rings are "
                                   "directions still missing. Turn the unit so that its faces point up, down and to "
                                   "every side."));
        m_coverageLabel->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Directions covered:"));
        m_restart->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Start again"));
    }
    void refresh() override {
        auto& m = m_logic.mag();
        m_sphere->setDirections(m.visitedDirections(), m.missingDirections());
        m_coverage->setValue(static_cast<int>(std::lround(100.0 * m.coverage())));
        const auto& r = m.result();
        if (r.points >= 10 && r.fieldStrengthUT > 0.0)
            m_quality->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Quality: residual %1 % · field %2 µT · %3 readings")
                                   .arg(QLocale().toString(100.0 * r.relativeResidual, 'f', 2))
                                   .arg(QLocale().toString(r.fieldStrengthUT, 'f', 1))
                                   .arg(r.points));
        else
            m_quality->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Quality: not enough readings yet."));
        if (m_logic.usingStoredSelfChecks()) {
            m_message->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The stored self-checks will be used."));
            m_message->setStyleSheet({});
        } else if (r.accepted()) {
            m_message->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Calibration accepted."));
            m_message->setStyleSheet(statusStyle(true));
        } else {
            m_message->setText(m.message());
            m_message->setStyleSheet(QStringLiteral("color: #8d6e00;"));
        }
    }

private:
    CoverageSphereWidget* m_sphere;
    QLabel *m_instructions, *m_coverageLabel, *m_quality, *m_message;
    QProgressBar* m_coverage;
    QPushButton* m_restart;
};

// --- 3. Dock -------------------------------------------------------------------------------
class DockPage : public StepPage {
public:
    explicit DockPage(CalibrationWizardLogic& logic) : StepPage(logic, WizardStep::Dock) {
        auto* form = new QFormLayout;
        m_stillLabel = new QLabel;
        m_still = new QProgressBar;
        m_still->setTextVisible(false);
        m_residualLabel = new QLabel;
        m_residual = new QLabel;
        m_leftLabel = new QLabel;
        m_left = new QLabel;
        m_left->setStyleSheet(QStringLiteral("font-size: 20pt; font-weight: bold;"));
        form->addRow(m_stillLabel, m_still);
        form->addRow(m_residualLabel, m_residual);
        form->addRow(m_leftLabel, m_left);
        m_body->addLayout(form);
        m_message = wrapLabel();
        m_body->addWidget(m_message);
        m_body->addStretch(1);
    }
    void retranslate() override {
        StepPage::retranslate();
        setSubTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Seat the shoulder sensor in the robot's calibration dock and let go: this ties the sensor's "
                       "Earth frame to the robot."));
        m_stillLabel->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Stillness:"));
        m_residualLabel->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Filter drift:"));
        m_leftLabel->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Time left:"));
    }
    void refresh() override {
        const auto& d = m_logic.dock();
        showStillness(m_still, d.stillnessLevel());
        m_residual->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "%1 °/s (converged below %2 °/s)")
                                .arg(QLocale().toString(d.residualDegPerS(), 'f', 2))
                                .arg(QLocale().toString(d.params().maxDriftDegPerS, 'f', 2)));
        m_left->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "%1 s").arg(QLocale().toString(d.timeLeftS(), 'f', 1)));
        m_message->setText(d.message());
        m_message->setStyleSheet(statusStyle(d.status() == DockStep::Status::Converged));
    }

private:
    QLabel *m_stillLabel, *m_residualLabel, *m_residual, *m_leftLabel, *m_left, *m_message;
    QProgressBar* m_still;
};

// --- 4. Placement ------------------------------------------------------------------------
/// An SVG picture of resources/placement/, drawn at the widget's size (Qt's SVG
/// image plugin, so it stays sharp at any DPI).
class SvgView : public QWidget {
public:
    explicit SvgView(const QString& resource, QWidget* parent = nullptr) : QWidget(parent), m_resource(resource) {
        setMinimumSize(220, 200);
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    }
    QSize sizeHint() const override { return {320, 280}; }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.fillRect(rect(), Qt::white);
        QImageReader reader(m_resource);
        QSize s = reader.size();
        if (!s.isValid()) {
            p.drawText(rect(), Qt::AlignCenter, m_resource);
            return;
        }
        const qreal dpr = devicePixelRatioF();
        s.scale(size() * dpr, Qt::KeepAspectRatio);
        reader.setScaledSize(s);
        QImage img = reader.read();
        img.setDevicePixelRatio(dpr);
        const QSizeF logical = QSizeF(img.size()) / dpr;
        p.drawImage(QPointF((width() - logical.width()) / 2.0, (height() - logical.height()) / 2.0), img);
    }

private:
    QString m_resource;
};

class PlacementPage : public StepPage {
public:
    explicit PlacementPage(CalibrationWizardLogic& logic) : StepPage(logic, WizardStep::Placement) {
        auto* row = new QHBoxLayout;
        for (int i = 0; i < 2; ++i) {
            auto* col = new QVBoxLayout;
            m_heading[i] = new QLabel;
            m_heading[i]->setStyleSheet(QStringLiteral("font-weight: bold;"));
            col->addWidget(m_heading[i]);
            col->addWidget(new SvgView(i == 0 ? QStringLiteral(":/placement/upper_arm_sensor.svg")
                                              : QStringLiteral(":/placement/shoulder_sensor.svg")),
                           1);
            m_text[i] = wrapLabel();
            col->addWidget(m_text[i]);
            row->addLayout(col, 1);
        }
        m_body->addLayout(row, 1);
        // Before strapping: the optional six-position check of the upper-arm accelerometer.
        m_accBox = new QGroupBox;
        auto* ab = new QVBoxLayout(m_accBox);
        auto* line = new QHBoxLayout;
        m_accStart = new QPushButton;
        m_accStart->setObjectName(QStringLiteral("accCheckStart"));
        line->addWidget(m_accStart);
        m_accFaces = new QLabel;
        m_accFaces->setObjectName(QStringLiteral("accCheckFaces"));
        line->addWidget(m_accFaces, 1);
        ab->addLayout(line);
        m_accMessage = wrapLabel();
        ab->addWidget(m_accMessage);
        m_body->addWidget(m_accBox);
        connect(m_accStart, &QPushButton::clicked, this, [this] { m_logic.setAccCheckActive(!m_logic.accCheckActive()); });
    }
    void refresh() override {
        const AccSixPositionStep& c = m_logic.accCheck();
        QStringList faces;
        for (int k = 0; k < 6; ++k)
            faces << (c.faceDone(k) ? QStringLiteral("<b style='color:#1a7f37'>%1 \u2713</b>") : QStringLiteral("<span style='color:#888'>%1</span>"))
                         .arg(AccSixPositionStep::faceName(k));
        m_accFaces->setText(faces.join(QStringLiteral(" &nbsp; ")));
        const bool started = m_logic.accCheckActive() || c.facesDone() > 0 || c.status() != AccSixPositionStep::Status::Collecting;
        m_accMessage->setText(started ? c.message() : QString());
        m_accMessage->setStyleSheet(c.status() == AccSixPositionStep::Status::Refused ? statusStyle(false)
                                    : c.status() == AccSixPositionStep::Status::Done   ? statusStyle(true)
                                                                                        : QString());
        m_accStart->setText(m_logic.accCheckActive()
                                ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Stop the check")
                                : QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Check the accelerometer"));
    }
    void retranslate() override {
        StepPage::retranslate();
        m_accBox->setTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard",
                                                       "Before strapping (optional): upper-arm accelerometer on its six faces"));
        setSubTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Strap each sensor as shown; the arrows are the accelerometer's axes."));
        m_heading[0]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Upper-arm sensor (accelerometer)"));
        m_text[0]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "On the lateral side of the upper arm, halfway between the acromion and the elbow, "
                              "strap snug. Its y axis points up the arm towards the shoulder, z out of the skin."));
        m_heading[1]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Shoulder sensor (MARG)"));
        m_text[1]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Flat on the acromion with double-sided tape and a strap. Its z axis points up, "
                              "y forwards; keep phones and metal away."));
    }

private:
    std::array<QLabel*, 2> m_heading{}, m_text{};
    QGroupBox* m_accBox = nullptr;
    QPushButton* m_accStart = nullptr;
    QLabel *m_accFaces = nullptr, *m_accMessage = nullptr;
};

// --- 5. Segment lengths ---------------------------------------------------------------------
class LengthsPage : public StepPage {
public:
    explicit LengthsPage(CalibrationWizardLogic& logic) : StepPage(logic, WizardStep::SegmentLengths) {
        auto* form = new QFormLayout;
        for (int i = 0; i < 2; ++i) {
            m_label[i] = new QLabel;
            m_spin[i] = new QDoubleSpinBox;
            m_spin[i]->setDecimals(1);
            m_spin[i]->setRange(5.0, 80.0);
            m_spin[i]->setSingleStep(0.5);
            m_spin[i]->setSuffix(QStringLiteral(" cm"));
            m_prev[i] = new QLabel;
            auto* row = new QHBoxLayout;
            row->addWidget(m_spin[i]);
            row->addWidget(m_prev[i], 1);
            form->addRow(m_label[i], row);
            connect(m_spin[i], &QDoubleSpinBox::valueChanged, this, [this] {
                m_logic.setSegmentLengths(m_spin[0]->value() / 100.0, m_spin[1]->value() / 100.0);
            });
        }
        m_body->addLayout(form);
        m_robotBox = new QGroupBox;
        auto* rb = new QVBoxLayout(m_robotBox);
        m_robotHelp = wrapLabel();
        rb->addWidget(m_robotHelp);
        auto* buttons = new QHBoxLayout;
        for (int i = 0; i < 3; ++i) {
            m_capture[i] = new QPushButton;
            buttons->addWidget(m_capture[i]);
            connect(m_capture[i], &QPushButton::clicked, this, [this, i] {
                m_logic.lengths().captureLandmark(static_cast<SegmentLengthStep::Landmark>(i));
                refresh();
                emit completeChanged();
            });
        }
        rb->addLayout(buttons);
        m_robotResult = wrapLabel();
        rb->addWidget(m_robotResult);
        m_body->addWidget(m_robotBox);
        m_findings = wrapLabel();
        m_body->addWidget(m_findings);
        m_body->addStretch(1);
    }
    void initializePage() override {
        StepPage::initializePage();
        for (int i = 0; i < 2; ++i) {
            const QSignalBlocker b(m_spin[i]);
            m_spin[i]->setValue(100.0 * (i == 0 ? m_logic.lengths().upperArmM() : m_logic.lengths().forearmM()));
        }
        refresh();
    }
    void retranslate() override {
        StepPage::retranslate();
        setSubTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Measure with a tape: upper arm from the lateral acromion to the radial head, forearm from the "
                       "radial head to the radial styloid."));
        m_label[0]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Upper arm:"));
        m_label[1]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Forearm:"));
        m_robotBox->setTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Check with the robot (optional)"));
        m_robotHelp->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Touch each landmark with the tip of the handle, hold it still and press its button."));
        m_capture[0]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Acromion"));
        m_capture[1]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Radial head"));
        m_capture[2]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Radial styloid"));
    }
    void refresh() override {
        auto& l = m_logic.lengths();
        const auto prev = [](std::optional<double> v) {
            return v ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "previous: %1 cm").arg(QLocale().toString(100.0 * *v, 'f', 1)) : QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "no previous value");
        };
        m_prev[0]->setText(prev(l.previousUpperArmM()));
        m_prev[1]->setText(prev(l.previousForearmM()));
        QStringList robot;
        if (const auto r = l.robotUpperArmM()) robot << QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "robot upper arm %1 cm").arg(QLocale().toString(100.0 * *r, 'f', 1));
        if (const auto r = l.robotForearmM()) robot << QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "robot forearm %1 cm").arg(QLocale().toString(100.0 * *r, 'f', 1));
        if (!l.captureMessage().isEmpty()) robot << l.captureMessage();
        m_robotResult->setText(robot.join(QStringLiteral(" · ")));
        m_robotBox->setVisible(m_logic.setup().robotExpected);
        QStringList f;
        for (const auto& x : l.check()) f << x.message;
        m_findings->setText(f.isEmpty() ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Lengths accepted.") : f.join(QLatin1Char('\n')));
        m_findings->setStyleSheet(statusStyle(f.isEmpty()));
    }

private:
    std::array<QLabel*, 2> m_label{}, m_prev{};
    std::array<QDoubleSpinBox*, 2> m_spin{};
    QGroupBox* m_robotBox;
    QLabel *m_robotHelp, *m_robotResult, *m_findings;
    std::array<QPushButton*, 3> m_capture{};
};

// --- 6. Reference pose -------------------------------------------------------------------------
class ReferencePage : public StepPage {
public:
    explicit ReferencePage(CalibrationWizardLogic& logic) : StepPage(logic, WizardStep::ReferencePose) {
        m_instructions = wrapLabel();
        m_body->addWidget(m_instructions);
        m_stillness.addTo(m_body);
        m_message = wrapLabel();
        m_body->addWidget(m_message);
        m_figures = wrapLabel();
        m_body->addWidget(m_figures);
        m_restart = new QPushButton;
        m_body->addWidget(m_restart, 0, Qt::AlignLeft);
        m_gonio = new QGroupBox;
        m_gonio->setCheckable(true);
        m_gonio->setChecked(false);
        auto* g = new QGridLayout(m_gonio);
        for (int i = 0; i < 5; ++i) {
            m_jointLabel[i] = new QLabel;
            m_joint[i] = new QDoubleSpinBox;
            m_joint[i]->setRange(-90.0, 90.0);
            m_joint[i]->setDecimals(0);
            m_joint[i]->setSuffix(QStringLiteral(" °"));
            g->addWidget(m_jointLabel[i], i / 3, (i % 3) * 2);
            g->addWidget(m_joint[i], i / 3, (i % 3) * 2 + 1);
            connect(m_joint[i], &QDoubleSpinBox::valueChanged, this, [this] { applyPosture(); });
        }
        connect(m_gonio, &QGroupBox::toggled, this, [this] { applyPosture(); });
        m_body->addWidget(m_gonio);
        m_body->addStretch(1);
        connect(m_restart, &QPushButton::clicked, this, [this] { m_logic.restartStep(); });
    }
    void applyPosture() {
        if (!m_gonio->isChecked()) {
            m_logic.setReferencePosture(std::nullopt);
        } else {
            core::JointVector q;
            for (int i = 0; i < 5; ++i) q[i] = m_joint[i]->value() * std::numbers::pi / 180.0;
            m_logic.setReferencePosture(q);
        }
        m_logic.restartStep();
    }
    void retranslate() override {
        StepPage::retranslate();
        setSubTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The patient holds the reference posture still for 3 s: upper arm hanging slightly away from "
                       "the trunk, elbow at 90°, hand on the handle, thumb up."));
        m_instructions->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Support the arm if needed; the countdown starts when every sensor is still."));
        m_stillness.retranslate();
        m_restart->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Start again"));
        m_gonio->setTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The patient cannot hold it: another posture, measured with a goniometer"));
        const char* names[5] = {QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizard", "Shoulder abduction"), QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizard", "Shoulder flexion"),
                                QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizard", "Shoulder rotation"), QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizard", "Elbow flexion (0 = 90°)"),
                                QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizard", "Forearm pronation")};
        for (int i = 0; i < 5; ++i) m_jointLabel[i]->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", names[i]));
    }
    void refresh() override {
        auto& r = m_logic.reference();
        m_stillness.show(r.stillnessLevel(), r.remainingS());
        m_message->setText(r.message());
        const bool passed = r.status() == ReferencePoseStep::Status::Passed;
        const bool failed = r.status() == ReferencePoseStep::Status::Failed;
        m_message->setStyleSheet(passed || failed ? statusStyle(passed) : QString());
        if (passed || r.reason() == ReferencePoseStep::Reason::ArmSensorMounting ||
            r.reason() == ReferencePoseStep::Reason::ShoulderSensorMounting)
            m_figures->setText(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Gravity vs expected: upper arm %1°, shoulder %2°")
                                   .arg(QLocale().toString(r.armGravityMismatchDeg(), 'f', 1))
                                   .arg(QLocale().toString(r.shoulderGravityMismatchDeg(), 'f', 1)));
        else
            m_figures->clear();
        m_restart->setVisible(failed || passed);
    }

private:
    StillnessCountdown m_stillness;
    QLabel *m_instructions, *m_message, *m_figures;
    QPushButton* m_restart;
    QGroupBox* m_gonio;
    std::array<QLabel*, 5> m_jointLabel{};
    std::array<QDoubleSpinBox*, 5> m_joint{};
};

// --- 7. Summary -----------------------------------------------------------------------------------
class SummaryPage : public StepPage {
public:
    explicit SummaryPage(CalibrationWizardLogic& logic) : StepPage(logic, WizardStep::Summary) {
        m_text = new QLabel;
        m_text->setTextFormat(Qt::RichText);
        m_text->setWordWrap(true);
        m_body->addWidget(m_text);
        m_body->addStretch(1);
    }
    void retranslate() override {
        StepPage::retranslate();
        setSubTitle(QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The sensor self-checks are stored with the unit and can be reused for a few days; the dock "
                       "and the reference pose belong to this session."));
    }
    void refresh() override {
        const CalibrationOutcome o = m_logic.outcome();
        const auto yes = [](bool ok) {
            return ok ? QStringLiteral("<span style='color:#2e7d32'>&#10004;</span>")
                      : QStringLiteral("<span style='color:#c62828'>&#10008;</span>");
        };
        QString html = QStringLiteral("<table cellspacing='6'>");
        const auto row = [&](bool ok, const QString& what, const QString& figure) {
            html += QStringLiteral("<tr><td>%1</td><td><b>%2</b></td><td>%3</td></tr>").arg(yes(ok), what.toHtmlEscaped(), figure.toHtmlEscaped());
        };
        if (o.selfChecksReused) {
            row(true, QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Sensor self-checks"), QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "reused from %1").arg(m_logic.storedSelfChecksDate()
                                                                           ? QLocale().toString(m_logic.storedSelfChecksDate()->toLocalTime(), QLocale::ShortFormat)
                                                                           : QString()));
        } else {
            const double b = o.gyroBiasRadPerS ? o.gyroBiasRadPerS->norm() * 180.0 / std::numbers::pi : 0.0;
            row(o.gyroBiasRadPerS.has_value(), QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Gyroscope bias"),
                o.gyroBiasRadPerS ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "%1 °/s (± %2)").arg(QLocale().toString(b, 'f', 3)).arg(QLocale().toString(o.gyroBiasStdErrRadPerS * 180.0 / std::numbers::pi, 'f', 4))
                                  : QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "not measured"));
            row(o.magFit.has_value(), QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Magnetometer"),
                o.magFit ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "coverage %1 %, residual %2 %, field %3 µT")
                               .arg(QLocale().toString(100.0 * o.magFit->coverage, 'f', 0))
                               .arg(QLocale().toString(100.0 * o.magFit->relativeResidual, 'f', 2))
                               .arg(QLocale().toString(o.magFit->fieldStrengthUT, 'f', 1))
                         : QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "not calibrated"));
        }
        row(o.margDock.has_value(), QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Dock"),
            o.margDock ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "%1 s, drift %2 °/s").arg(QLocale().toString(o.margDock->durationS(), 'f', 1)).arg(QLocale().toString(o.dockResidualDegPerS, 'f', 2))
                       : QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "not done"));
        row(m_logic.lengths().check().empty(), QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Segment lengths"),
            QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "upper arm %1 cm, forearm %2 cm").arg(QLocale().toString(100.0 * o.upperArmLengthM, 'f', 1)).arg(QLocale().toString(100.0 * o.forearmLengthM, 'f', 1)));
        row(o.referencePose.has_value(), QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "Reference pose"),
            o.referencePose ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "gravity vs expected: upper arm %1°, shoulder %2°%3")
                                  .arg(QLocale().toString(o.armGravityMismatchDeg, 'f', 1))
                                  .arg(QLocale().toString(o.shoulderGravityMismatchDeg, 'f', 1))
                                  .arg(o.referenceQRad ? QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", " (goniometer posture)") : QString())
                            : QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "not done"));
        html += QStringLiteral("</table>");
        if (!o.complete) html += QStringLiteral("<p style='color:#c62828'>") + QCoreApplication::translate("armrehab::ui::calibration::CalibrationWizard", "The calibration is incomplete: go back to the steps marked with a cross.").toHtmlEscaped() + QStringLiteral("</p>");
        m_text->setText(html);
    }
    bool isComplete() const override { return m_logic.outcome().complete; }

private:
    QLabel* m_text;
};

}  // namespace

// --- CoverageSphereWidget ------------------------------------------------------------------------
CoverageSphereWidget::CoverageSphereWidget(QWidget* parent) : QWidget(parent) {
    setMinimumSize(240, 130);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

QSize CoverageSphereWidget::sizeHint() const { return {360, 200}; }

void CoverageSphereWidget::setDirections(std::vector<Eigen::Vector3d> visited, std::vector<Eigen::Vector3d> missing) {
    m_visited = std::move(visited);
    m_missing = std::move(missing);
    update();
}

void CoverageSphereWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) update();
    QWidget::changeEvent(event);
}

void CoverageSphereWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const int textH = fontMetrics().height() + 4;
    const double r = std::max(10.0, std::min((width() - 30) / 4.0, (height() - 2 * textH - 10) / 2.0));
    const double cy = textH + (height() - textH) / 2.0;
    const QPointF centres[2] = {QPointF(width() / 4.0, cy), QPointF(3.0 * width() / 4.0, cy)};
    const QString titles[2] = {tr("+z half (from above)"), tr("−z half (from below)")};
    for (int h = 0; h < 2; ++h) {
        p.setPen(QPen(palette().color(QPalette::Mid), 1.5));
        p.setBrush(palette().color(QPalette::AlternateBase));
        p.drawEllipse(centres[h], r, r);
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QRectF(centres[h].x() - r - 10, cy - r - textH - 2, 2 * r + 20, textH), Qt::AlignCenter, titles[h]);
    }
    const auto project = [&](const Eigen::Vector3d& d, int& half) {
        half = d.z() >= 0.0 ? 0 : 1;
        // Seen from below, x is mirrored so both discs are views from outside.
        const double x = half == 0 ? d.x() : -d.x();
        return QPointF(centres[half].x() + r * x, centres[half].y() - r * d.y());
    };
    p.setPen(QPen(QColor(150, 150, 150), 2.0));
    p.setBrush(Qt::NoBrush);
    for (const auto& d : m_missing) {
        int h = 0;
        p.drawEllipse(project(d, h), 0.09 * r, 0.09 * r);
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(46, 125, 50, 170));
    for (const auto& d : m_visited) {
        int h = 0;
        p.drawEllipse(project(d, h), 2.2, 2.2);
    }
}

// --- CalibrationWizard ---------------------------------------------------------------------------
CalibrationWizard::CalibrationWizard(CalibrationWizardLogic& logic, PairingLogic* pairing, QWidget* parent)
    : QWizard(parent), m_logic(logic), m_pairing(pairing) {
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnStartPage);
    setPage(static_cast<int>(WizardStep::Pairing), new PairingPage(logic, pairing));
    setPage(static_cast<int>(WizardStep::GyroBias), new GyroPage(logic));
    setPage(static_cast<int>(WizardStep::MagCalibration), new MagPage(logic));
    setPage(static_cast<int>(WizardStep::Dock), new DockPage(logic));
    setPage(static_cast<int>(WizardStep::Placement), new PlacementPage(logic));
    setPage(static_cast<int>(WizardStep::SegmentLengths), new LengthsPage(logic));
    setPage(static_cast<int>(WizardStep::ReferencePose), new ReferencePage(logic));
    setPage(static_cast<int>(WizardStep::Summary), new SummaryPage(logic));
    setStartId(static_cast<int>(WizardStep::Pairing));
    setMinimumSize(760, 560);
    retranslate();
}

void CalibrationWizard::setPersistence(db::Repository* repository, db::SensorStore* store, qint64 patientId) {
    m_repository = repository;
    m_store = store;
    m_patientId = patientId;
}

bool CalibrationWizard::saveResults(QString* error) {
    const CalibrationOutcome o = m_logic.outcome();
    try {
        if (m_repository && m_patientId > 0) {
            db::Patient p = m_repository->patient(m_patientId);
            p.upperArmLengthM = o.upperArmLengthM;
            p.forearmLengthM = o.forearmLengthM;
            m_repository->updatePatient(p);
        }
        if (m_store && m_pairing && !o.selfChecksReused && o.magFit && o.gyroBiasRadPerS) {
            if (const auto id = m_pairing->sensorId(ShimmerRole::Shoulder))
                m_store->addCalibration(*id, QStringLiteral("marg_self_check"), m_logic.selfCheckJson());
        }
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

void CalibrationWizard::accept() {
    QString error;
    if (m_acceptHandler ? !m_acceptHandler(&error) : !saveResults(&error)) {
        setWindowTitle(tr("Calibration — not saved: %1").arg(error));
        return;
    }
    QWizard::accept();
}

void CalibrationWizard::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWizard::changeEvent(event);
}

void CalibrationWizard::retranslate() { setWindowTitle(tr("Sensor pairing and calibration")); }

}  // namespace armrehab::ui::calibration
