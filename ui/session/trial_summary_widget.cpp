// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/session/trial_summary_widget.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <iterator>

namespace armrehab::ui {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

QString jointLabel(db::Joint joint) {
    switch (joint) {
        case db::Joint::ShoulderAbduction: return TrialSummaryWidget::tr("Shoulder abduction");
        case db::Joint::ShoulderFlexion: return TrialSummaryWidget::tr("Shoulder flexion");
        case db::Joint::ShoulderRotation: return TrialSummaryWidget::tr("Shoulder rotation");
        case db::Joint::ElbowFlexion: return TrialSummaryWidget::tr("Elbow flexion");
        case db::Joint::ForearmPronation: return TrialSummaryWidget::tr("Forearm pronation");
    }
    return {};
}

QString degrees(double rad) { return QLocale().toString(rad * kDegPerRad, 'f', 1); }

const db::JointRange* findJoint(const std::vector<db::JointRange>& rom, db::Joint joint) {
    for (const db::JointRange& r : rom) {
        if (r.joint == joint) return &r;
    }
    return nullptr;
}

}  // namespace

TrialSummaryWidget::TrialSummaryWidget(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("trialSummary"));
    auto* layout = new QVBoxLayout(this);
    m_title = new QLabel(this);
    m_title->setObjectName(QStringLiteral("summaryTitle"));
    QFont big = m_title->font();
    big.setPointSizeF(big.pointSizeF() * 1.6);
    big.setBold(true);
    m_title->setFont(big);
    layout->addWidget(m_title);
    m_headline = new QLabel(this);
    m_headline->setObjectName(QStringLiteral("summaryHeadline"));
    m_headline->setWordWrap(true);
    QFont mid = m_headline->font();
    mid.setPointSizeF(mid.pointSizeF() * 1.2);
    m_headline->setFont(mid);
    layout->addWidget(m_headline);

    auto* row = new QHBoxLayout;
    m_rom = new QTableWidget(5, 3, this);
    m_rom->setObjectName(QStringLiteral("summaryRom"));
    m_rom->verticalHeader()->setVisible(false);
    m_rom->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_rom->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_rom->horizontalHeader()->setStretchLastSection(true);
    row->addWidget(m_rom, 3);
    m_mapHolder = new QWidget(this);
    auto* mapLayout = new QVBoxLayout(m_mapHolder);
    mapLayout->setContentsMargins(0, 0, 0, 0);
    m_compensation = new QLabel(m_mapHolder);
    m_compensation->setObjectName(QStringLiteral("summaryCompensation"));
    m_compensation->setWordWrap(true);
    mapLayout->addWidget(m_compensation);
    row->addWidget(m_mapHolder, 2);
    layout->addLayout(row, 2);

    m_movements = new QTableWidget(0, 4 + static_cast<int>(std::size(db::kAllJoints)), this);
    m_movements->setObjectName(QStringLiteral("summaryMovements"));
    m_movements->verticalHeader()->setVisible(false);
    m_movements->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Every column as wide as its contents (headers on two lines, so that nine
    // columns fit beside the side panel in Spanish too), the five joints share
    // what is left.
    m_movements->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    for (int c = 4; c < m_movements->columnCount(); ++c)
        m_movements->horizontalHeader()->setSectionResizeMode(c, QHeaderView::Stretch);
    m_movements->horizontalHeader()->setMinimumSectionSize(40);
    layout->addWidget(m_movements, 3);
    retranslate();
}

void TrialSummaryWidget::setCompensationMap(QWidget* map) {
    map->setParent(m_mapHolder);
    m_mapHolder->layout()->addWidget(map);
}

void TrialSummaryWidget::showTrial(int trialIndex, bool trunkRestraint, bool aborted, int plannedMovements,
                                   const db::TrialResults& results, const QString& problem) {
    m_trial = trialIndex;
    m_restraint = trunkRestraint;
    m_aborted = aborted;
    m_planned = plannedMovements;
    m_results = results;
    m_problem = problem;
    m_events = problem.isEmpty() ? static_cast<int>(results.compensationEvents.size()) : 0;
    retranslate();
}

QString TrialSummaryWidget::romText(db::Joint joint) const {
    const db::JointRange* r = findJoint(m_results.rom, joint);
    return r ? degrees(r->rangeRad) : QString();
}

QString TrialSummaryWidget::headline() const { return m_headline->text(); }

void TrialSummaryWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void TrialSummaryWidget::retranslate() {
    m_title->setText(m_trial == 0 ? tr("Trial summary")
                                  : (m_restraint ? tr("Trial %1 — with trunk restraint")
                                                 : tr("Trial %1 — without trunk restraint"))
                                        .arg(m_trial));
    m_rom->setHorizontalHeaderLabels({tr("Joint"), tr("Range of motion (°)"), tr("Min … max (°)")});
    // The range of each joint per movement, all five: a therapist compares
    // movements towards different targets joint by joint.
    // Nine columns beside the side panel: each header wrapped at word breaks
    // into lines of at most 14 characters (the Spanish ones are a third longer
    // than the English: "Desplazamiento / del hombro / (cm)").
    QStringList heads{tr("Movement"),          tr("Target"),          tr("Duration (s)"),
                      tr("Shoulder moved (cm)"), tr("Abduction ROM (°)"), tr("Flexion ROM (°)"),
                      tr("Rotation ROM (°)"),  tr("Elbow ROM (°)"),     tr("Pronation ROM (°)")};
    for (QString& h : heads) {
        QString wrapped;
        qsizetype line = 0;
        for (const QString& word : h.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
            if (line > 0 && line + 1 + word.size() > 14) {
                wrapped += QLatin1Char('\n');
                line = 0;
            } else if (line > 0) {
                wrapped += QLatin1Char(' ');
                ++line;
            }
            wrapped += word;
            line += word.size();
        }
        h = wrapped;
    }
    m_movements->setHorizontalHeaderLabels(heads);
    // However small the screen (a maximised window on 1366 × 768), the table
    // of movements shows this many whole rows beside the ROM table and the
    // map, which give way first; the rest scrolls. The header's height
    // follows the wrapped labels, so this is set again with each language.
    constexpr int kMovementRowsAlwaysShown = 5;
    m_movements->setMinimumHeight(m_movements->horizontalHeader()->sizeHint().height() +
                                  kMovementRowsAlwaysShown * m_movements->verticalHeader()->defaultSectionSize() +
                                  2 * m_movements->frameWidth());
    if (!m_problem.isEmpty()) {
        m_headline->setText(tr("No results for this trial: %1").arg(m_problem));
        m_rom->clearContents();
        m_movements->setRowCount(0);
        m_compensation->clear();
        return;
    }
    const QLocale locale;
    QString head = tr("%1 of %2 movements").arg(m_results.movementsDetected).arg(m_planned);
    if (m_results.maxShoulderDisplacementM) {
        head += QStringLiteral(" · ") + tr("shoulder moved up to %1 cm")
                                            .arg(locale.toString(*m_results.maxShoulderDisplacementM * 100.0, 'f', 1));
    }
    if (m_aborted) head += QStringLiteral(" · ") + tr("stopped early (aborted)");
    m_headline->setText(head);
    int row = 0;
    for (db::Joint joint : db::kAllJoints) {
        const db::JointRange* r = findJoint(m_results.rom, joint);
        m_rom->setItem(row, 0, new QTableWidgetItem(jointLabel(joint)));
        m_rom->setItem(row, 1, new QTableWidgetItem(r ? degrees(r->rangeRad) : tr("not observed")));
        m_rom->setItem(row, 2, new QTableWidgetItem(
                                   r ? QStringLiteral("%1 … %2").arg(degrees(r->minRad), degrees(r->maxRad)) : QString()));
        if (QTableWidgetItem* item = m_rom->item(row, 1)) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        ++row;
    }
    m_movements->setRowCount(static_cast<int>(m_results.movements.size()));
    for (int i = 0; i < static_cast<int>(m_results.movements.size()); ++i) {
        const db::MovementResult& m = m_results.movements[static_cast<std::size_t>(i)];
        const auto cell = [&](int col, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            if (col > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_movements->setItem(i, col, item);
        };
        cell(0, QString::number(m.index + 1));
        cell(1, m.targetIndex ? QString::number(*m.targetIndex + 1) : QString());
        cell(2, m.tStartS && m.tEndS ? locale.toString(*m.tEndS - *m.tStartS, 'f', 1) : QString());
        cell(3, m.maxShoulderDisplacementM ? locale.toString(*m.maxShoulderDisplacementM * 100.0, 'f', 1) : QString());
        int col = 4;
        for (db::Joint joint : db::kAllJoints) {
            const db::JointRange* r = findJoint(m.rom, joint);
            cell(col, r ? degrees(r->rangeRad) : tr("—"));
            if (!r) {
                m_movements->item(i, col)->setToolTip(
                    tr("Not observed in this movement: a sensor was missing or its readings were left out."));
            }
            ++col;
        }
    }
    m_compensation->setText(m_events == 0 ? tr("No trunk compensation in this trial.")
                                          : tr("Trunk compensation: %n event(s).", nullptr, m_events));
}

}  // namespace armrehab::ui
