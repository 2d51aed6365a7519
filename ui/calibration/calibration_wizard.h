// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The calibration wizard's widgets (issue 13): one QWizard page per step of
// CalibrationWizardLogic; the pages only show the logic and forward the
// therapist's actions to it. Page ids are the WizardStep values.

#include "ui/calibration/calibration_wizard_logic.h"

#include <QWidget>
#include <QWizard>

#include <functional>

class QLabel;
class QProgressBar;

namespace armrehab::db {
class Repository;
}

namespace armrehab::ui::calibration {

/// Sphere of the magnetometer's field directions (sensor frame): two discs
/// (the +z and −z hemispheres seen from outside), visited readings as dots,
/// the bins still missing as grey rings.
class CoverageSphereWidget : public QWidget {
    Q_OBJECT
public:
    explicit CoverageSphereWidget(QWidget* parent = nullptr);
    void setDirections(std::vector<Eigen::Vector3d> visited, std::vector<Eigen::Vector3d> missing);
    [[nodiscard]] QSize sizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    std::vector<Eigen::Vector3d> m_visited, m_missing;
};

class CalibrationWizard : public QWizard {
    Q_OBJECT
public:
    /// `pairing` may be null (the units are connected elsewhere: the pairing
    /// page then only says so). Neither is owned.
    CalibrationWizard(CalibrationWizardLogic& logic, PairingLogic* pairing, QWidget* parent = nullptr);

    /// Where accept() stores the results: the lengths on the patient
    /// (Repository), the self-checks per sensor (SensorStore). Optional.
    void setPersistence(db::Repository* repository, db::SensorStore* store, qint64 patientId);
    /// Stores the results (accept() calls it). Returns false with the reason.
    bool saveResults(QString* error = nullptr);

    [[nodiscard]] CalibrationWizardLogic& logic() { return m_logic; }
    [[nodiscard]] PairingLogic* pairing() { return m_pairing; }

    /// Replaces what accept() does: `handler` stores and applies the results
    /// (the session runner: meta.json, self-checks, lengths) and returns false
    /// with the reason to keep the wizard open.
    void setAcceptHandler(std::function<bool(QString*)> handler) { m_acceptHandler = std::move(handler); }

    void accept() override;

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    CalibrationWizardLogic& m_logic;
    PairingLogic* m_pairing;
    db::Repository* m_repository = nullptr;
    db::SensorStore* m_store = nullptr;
    qint64 m_patientId = 0;
    std::function<bool(QString*)> m_acceptHandler;
};

}  // namespace armrehab::ui::calibration
