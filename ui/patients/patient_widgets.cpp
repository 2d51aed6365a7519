// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/patients/patient_widgets.h"

#include <QAction>
#include <QComboBox>
#include <QDateEdit>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QIdentityProxyModel>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QStackedWidget>
#include <QTableView>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace armrehab::ui {
namespace {

using Field = PatientEditor::Field;

/// The "unknown" value of a date edit (shown as its special text).
const QDate kUnknownDate(1899, 12, 31);

QLabel* makeMessage(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: #b00020;"));
    label->setVisible(false);
    return label;
}

QTableView* makeTable(QWidget* parent) {
    auto* table = new QTableView(parent);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setStretchLastSection(true);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->setAlternatingRowColors(true);
    return table;
}

}  // namespace

/// The session history in the user's language: column titles, arm side,
/// yes/no, dates in the locale (the db model's own strings are English).
class SessionHistoryDisplay : public QIdentityProxyModel {
    Q_OBJECT
public:
    using QIdentityProxyModel::QIdentityProxyModel;

    QVariant data(const QModelIndex& index, int role) const override {
        if (role == Qt::DisplayRole) {
            const QVariant raw = QIdentityProxyModel::data(index, db::kRawValueRole);
            switch (index.column()) {
                case db::SessionHistoryModel::StartedAt:
                    return QLocale().toString(raw.toDateTime().toLocalTime(), QLocale::ShortFormat);
                case db::SessionHistoryModel::ArmSide: return PatientChoices::label(raw.toString());
                case db::SessionHistoryModel::TrunkRestraint: return raw.toBool() ? tr("yes") : tr("no");
                case db::SessionHistoryModel::MaxShoulderDisplacement:
                    return raw.isValid() && !raw.isNull() ? tr("%1 cm").arg(QLocale().toString(raw.toDouble() * 100.0, 'f', 1))
                                                          : QString();
                default: break;
            }
        }
        return QIdentityProxyModel::data(index, role);
    }

    QVariant headerData(int section, Qt::Orientation orientation, int role) const override {
        if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
            return QIdentityProxyModel::headerData(section, orientation, role);
        }
        switch (section) {
            case db::SessionHistoryModel::StartedAt: return tr("Date");
            case db::SessionHistoryModel::Therapist: return tr("Therapist");
            case db::SessionHistoryModel::ArmSide: return tr("Arm");
            case db::SessionHistoryModel::Trials: return tr("Trials");
            case db::SessionHistoryModel::Movements: return tr("Movements");
            case db::SessionHistoryModel::TrunkRestraint: return tr("Trunk restraint");
            case db::SessionHistoryModel::MaxShoulderDisplacement: return tr("Max. shoulder displacement");
            case db::SessionHistoryModel::CompensationEvents: return tr("Compensation events");
            case db::SessionHistoryModel::RecordingFolder: return tr("Recording");
            default: return QIdentityProxyModel::headerData(section, orientation, role);
        }
    }
};

// --- PatientListWidget ---------------------------------------------------------------------------

PatientListWidget::PatientListWidget(PatientBrowser& browser, QWidget* parent) : QWidget(parent), m_browser(browser) {
    setObjectName(QStringLiteral("patientListWidget"));
    m_search = new QLineEdit(this);
    m_search->setObjectName(QStringLiteral("patientSearch"));
    m_search->setClearButtonEnabled(true);
    m_search->setPlaceholderText(tr("Search record number or name (%1)")
                                     .arg(QKeySequence(QKeySequence::Find).toString(QKeySequence::NativeText)));
    m_search->setAccessibleName(tr("Search patients"));
    m_side = new QComboBox(this);
    m_side->setObjectName(QStringLiteral("affectedSideFilter"));
    m_side->setAccessibleName(tr("Affected side filter"));
    m_side->addItem(tr("Any affected side"), QString());
    for (const QString& code : PatientChoices::affectedSideCodes()) {
        m_side->addItem(tr("Affected: %1").arg(PatientChoices::label(code)), code);
    }

    m_active = new QComboBox(this);
    m_active->setObjectName(QStringLiteral("activeFilter"));
    m_active->setAccessibleName(tr("Active patients filter"));
    m_active->addItem(tr("Active patients"), static_cast<int>(ActiveFilter::Active));
    m_active->addItem(tr("Inactive patients"), static_cast<int>(ActiveFilter::Inactive));
    m_active->addItem(tr("All patients"), static_cast<int>(ActiveFilter::All));
    m_active->setCurrentIndex(m_active->findData(static_cast<int>(m_browser.model()->activeFilter())));

    m_toggleActive = new QAction(tr("&Deactivate patient"), this);
    m_toggleActive->setObjectName(QStringLiteral("actionToggleActive"));
    m_toggleActive->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_D));
    m_toggleActive->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(m_toggleActive);
    auto* toggleButton = new QToolButton(this);
    toggleButton->setObjectName(QStringLiteral("toggleActiveButton"));
    toggleButton->setDefaultAction(m_toggleActive);
    toggleButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_notice = new QLabel(this);
    m_notice->setObjectName(QStringLiteral("patientNotice"));
    m_notice->setWordWrap(true);

    m_newPatient = new QAction(tr("&New patient…"), this);
    m_newPatient->setObjectName(QStringLiteral("actionNewPatient"));
    m_newPatient->setShortcut(QKeySequence::New);
    m_newPatient->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_newPatient->setStatusTip(tr("Create a patient record"));
    addAction(m_newPatient);
    m_find = new QAction(tr("&Find patient"), this);
    m_find->setObjectName(QStringLiteral("actionFindPatient"));
    m_find->setShortcut(QKeySequence::Find);
    m_find->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_find->setStatusTip(tr("Search the patient list"));
    addAction(m_find);
    auto* newButton = new QToolButton(this);
    newButton->setObjectName(QStringLiteral("newPatientButton"));
    newButton->setDefaultAction(m_newPatient);
    newButton->setToolButtonStyle(Qt::ToolButtonTextOnly);

    m_table = makeTable(this);
    m_table->setObjectName(QStringLiteral("patientTable"));
    m_table->setAccessibleName(tr("Patients"));
    m_table->setModel(m_browser.model());
    m_table->setSortingEnabled(true);
    m_table->sortByColumn(db::PatientListModel::FamilyName, Qt::AscendingOrder);
    m_noMatch = new QLabel(this);
    m_noMatch->setObjectName(QStringLiteral("noMatch"));
    m_noMatch->setWordWrap(true);
    m_noMatch->setVisible(false);
    m_count = new QLabel(this);
    m_count->setObjectName(QStringLiteral("patientCount"));

    auto* listPage = new QWidget(this);
    auto* listLayout = new QVBoxLayout(listPage);
    listLayout->setContentsMargins(0, 0, 0, 0);
    listLayout->addWidget(m_table, 1);
    listLayout->addWidget(m_noMatch);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(m_count, 1);
    bottom->addWidget(toggleButton);
    listLayout->addLayout(bottom);
    listLayout->addWidget(m_notice);

    auto* emptyPage = new QWidget(this);
    emptyPage->setObjectName(QStringLiteral("emptyState"));
    auto* emptyLayout = new QVBoxLayout(emptyPage);
    auto* emptyText = new QLabel(tr("No patients yet. Create the first record to start a session."), emptyPage);
    emptyText->setWordWrap(true);
    emptyText->setAlignment(Qt::AlignCenter);
    QFont big = emptyText->font();
    big.setPointSizeF(big.pointSizeF() * 1.2);
    emptyText->setFont(big);
    m_createFirst = new QPushButton(tr("Create the first patient"), emptyPage);
    m_createFirst->setObjectName(QStringLiteral("createFirstPatient"));
    m_createFirst->setDefault(true);
    emptyLayout->addStretch(1);
    emptyLayout->addWidget(emptyText);
    emptyLayout->addWidget(m_createFirst, 0, Qt::AlignHCenter);
    emptyLayout->addStretch(2);

    m_pages = new QStackedWidget(this);
    m_pages->addWidget(listPage);
    m_pages->addWidget(emptyPage);

    // The search on a line of its own, the filters and "New patient…" under
    // it: on one line, beside the patient record on a 1366 px screen, the
    // search field was squeezed to its first letter.
    auto* filters = new QHBoxLayout;
    filters->addWidget(m_side);
    filters->addWidget(m_active);
    filters->addStretch(1);
    filters->addWidget(newButton);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_search);
    layout->addLayout(filters);
    layout->addWidget(m_pages, 1);
    setTabOrder(m_search, m_side);
    setTabOrder(m_side, m_active);
    setTabOrder(m_active, newButton);
    setTabOrder(newButton, m_table);

    connect(m_search, &QLineEdit::textChanged, &m_browser, &PatientBrowser::setSearchText);
    connect(m_side, &QComboBox::currentIndexChanged, this,
            [this] { m_browser.setAffectedSide(m_side->currentData().toString()); });
    connect(m_active, &QComboBox::currentIndexChanged, this,
            [this] { m_browser.setActiveFilter(static_cast<ActiveFilter>(m_active->currentData().toInt())); });
    connect(&m_browser, &PatientBrowser::countsChanged, this, &PatientListWidget::updateState);
    connect(m_toggleActive, &QAction::triggered, this, &PatientListWidget::toggleActive);
    connect(m_find, &QAction::triggered, this, [this] {
        m_search->setFocus(Qt::ShortcutFocusReason);
        m_search->selectAll();
    });
    connect(m_newPatient, &QAction::triggered, this, &PatientListWidget::newPatientRequested);
    connect(m_createFirst, &QPushButton::clicked, this, &PatientListWidget::newPatientRequested);
    connect(m_table, &QTableView::activated, this, [this](const QModelIndex& index) {
        emit patientActivated(m_browser.model()->patientIdAt(index.row()));
    });
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this] {
        updateToggleAction();
        emit currentPatientChanged(currentPatientId());
    });
    // Enter in the search field opens the only (or first) match.
    connect(m_search, &QLineEdit::returnPressed, this, [this] {
        if (m_browser.visibleCount() > 0) emit patientActivated(m_browser.model()->patientIdAt(0));
    });
    updateState();
}

bool PatientListWidget::showsEmptyState() const { return m_pages->currentIndex() == 1; }

qint64 PatientListWidget::currentPatientId() const {
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    return current.isValid() ? m_browser.model()->patientIdAt(current.row()) : 0;
}

void PatientListWidget::updateState() {
    const bool empty = m_browser.isDatabaseEmpty();
    m_pages->setCurrentIndex(empty ? 1 : 0);
    m_search->setEnabled(!empty);
    m_side->setEnabled(!empty);
    m_active->setEnabled(!empty);
    updateToggleAction();
    const int visible = m_browser.visibleCount();
    const int total = m_browser.totalCount();
    // A count after a colon: no plural to get wrong ("1 patients").
    m_count->setText(visible == total ? tr("Patients: %1").arg(total)
                                      : tr("Patients shown: %1 of %2").arg(visible).arg(total));
    const bool noMatch = !empty && visible == 0;
    m_noMatch->setVisible(noMatch);
    if (noMatch) {
        const bool onlyInactiveLeft = m_browser.model()->activeFilter() == ActiveFilter::Active &&
                                      m_search->text().trimmed().isEmpty() && m_side->currentIndex() <= 0;
        m_noMatch->setText(onlyInactiveLeft ? tr("No active patient. Choose “Inactive patients” or “All patients” to see the others.")
                           : m_search->text().trimmed().isEmpty()
                               ? tr("No patient matches the filter.")
                               : tr("No patient matches “%1”. Check the spelling, or create a new patient (%2).")
                                     .arg(m_search->text().trimmed(),
                                          QKeySequence(QKeySequence::New).toString(QKeySequence::NativeText)));
    }
}

void PatientListWidget::updateToggleAction() {
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    const bool any = current.isValid();
    const bool active = !any || m_browser.model()->isActiveAt(current.row());
    m_toggleActive->setEnabled(any);
    m_toggleActive->setText(active ? tr("&Deactivate patient") : tr("&Reactivate patient"));
    m_toggleActive->setStatusTip(active ? tr("Hide the patient from the active list; the record and history stay")
                                        : tr("Show the patient in the active list again"));
}

void PatientListWidget::toggleActive() {
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    if (!current.isValid()) return;
    const int row = current.row();
    const qint64 id = m_browser.model()->patientIdAt(row);
    const bool active = m_browser.model()->isActiveAt(row);
    const QString name = m_browser.model()->index(row, db::PatientListModel::GivenName).data().toString() +
                         QLatin1Char(' ') +
                         m_browser.model()->data(m_browser.model()->index(row, db::PatientListModel::FamilyName),
                                                 db::kRawValueRole).toString();
    if (!m_browser.setPatientActive(id, !active)) {
        m_notice->setText(m_browser.lastError());
        m_notice->setStyleSheet(QStringLiteral("color: #b00020;"));
        return;
    }
    m_notice->setStyleSheet(QString());
    m_notice->setText(active ? tr("%1 was deactivated: the record and its sessions are kept. "
                                  "Find it under “Inactive patients”.").arg(name.trimmed())
                             : tr("%1 is active again.").arg(name.trimmed()));
}

// --- PatientEditorWidget ----------------------------------------------------------------------------

void PatientEditorWidget::addChoice(QComboBox* combo, const QStringList& codes) {
    for (const QString& code : codes) combo->addItem(PatientChoices::label(code), code);
}

PatientEditorWidget::PatientEditorWidget(PatientEditor& editor, QWidget* parent) : QWidget(parent), m_editor(editor) {
    setObjectName(QStringLiteral("patientEditorWidget"));
    m_title = new QLabel(this);
    m_title->setObjectName(QStringLiteral("editorTitle"));
    QFont titleFont = m_title->font();
    titleFont.setBold(true);
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.2);
    m_title->setFont(titleFont);

    auto line = [this](Field f, const char* name) {
        auto* edit = new QLineEdit(this);
        edit->setObjectName(QLatin1String(name));
        m_fields[f] = edit;
        connect(edit, &QLineEdit::textEdited, this, [this, f](const QString& t) { m_editor.edit(f, t); });
        connect(edit, &QLineEdit::editingFinished, &m_editor, &PatientEditor::finishEdit);
        return edit;
    };
    auto date = [this](Field f, const char* name) {
        auto* edit = new QDateEdit(this);
        edit->setObjectName(QLatin1String(name));
        edit->setCalendarPopup(true);
        edit->setDisplayFormat(patientDateFormat());
        edit->setDateRange(kUnknownDate, QDate(2100, 12, 31));
        edit->setSpecialValueText(tr("unknown"));
        m_fields[f] = edit;
        connect(edit, &QDateEdit::dateChanged, this, [this, f](QDate d) {
            if (m_updating) return;
            m_editor.edit(f, d == kUnknownDate ? QDate() : d);
        });
        connect(edit, &QDateEdit::editingFinished, &m_editor, &PatientEditor::finishEdit);
        return edit;
    };
    auto choice = [this](Field f, const char* name, const QStringList& codes) {
        auto* combo = new QComboBox(this);
        combo->setObjectName(QLatin1String(name));
        addChoice(combo, codes);
        m_fields[f] = combo;
        connect(combo, &QComboBox::activated, this, [this, f, combo](int) {
            m_editor.edit(f, combo->currentData());
            m_editor.finishEdit();
        });
        return combo;
    };

    QLineEdit* record = line(Field::RecordNumber, "recordNumber");
    QLineEdit* family = line(Field::FamilyName, "familyName");
    QLineEdit* given = line(Field::GivenName, "givenName");
    QDateEdit* birth = date(Field::DateOfBirth, "dateOfBirth");
    QComboBox* sex = choice(Field::Sex, "sex", PatientChoices::sexCodes());
    QComboBox* affected = choice(Field::AffectedSide, "affectedSide", PatientChoices::affectedSideCodes());
    QComboBox* dominant = choice(Field::DominantSide, "dominantSide", PatientChoices::dominantSideCodes());
    QLineEdit* diagnosis = line(Field::Diagnosis, "diagnosis");
    diagnosis->setPlaceholderText(tr("e.g. ischaemic stroke, left MCA"));
    QDateEdit* onset = date(Field::OnsetDate, "onsetDate");
    QLineEdit* upperArm = line(Field::UpperArmCm, "upperArmCm");
    QLineEdit* forearm = line(Field::ForearmCm, "forearmCm");
    QLineEdit* caution = line(Field::CautionCm, "cautionCm");
    QLineEdit* alert = line(Field::AlertCm, "alertCm");
    QLineEdit* alertShare = line(Field::AlertPercent, "alertPercent");
    auto* notes = new QPlainTextEdit(this);
    notes->setObjectName(QStringLiteral("notes"));
    notes->setTabChangesFocus(true);
    m_fields[Field::Notes] = notes;
    connect(notes, &QPlainTextEdit::textChanged, this, [this, notes] {
        if (!m_updating) m_editor.edit(Field::Notes, notes->toPlainText());
    });
    const int lineHeight = fontMetrics().lineSpacing();
    notes->setFixedHeight(lineHeight * 4 + 2 * notes->frameWidth() + 8);

    for (const auto& [field, widget] : m_fields) {
        m_messages[field] = makeMessage(this);
        m_messages[field]->setObjectName(widget->objectName() + QStringLiteral("Message"));
        widget->installEventFilter(this);
    }
    auto withMessage = [this](Field f, QWidget* field, QLabel* hint = nullptr) {
        auto* box = new QWidget(this);
        auto* v = new QVBoxLayout(box);
        v->setContentsMargins(0, 0, 0, 0);
        v->setSpacing(2);
        if (hint) {
            auto* h = new QHBoxLayout;
            h->addWidget(field, 1);
            h->addWidget(hint);
            v->addLayout(h);
        } else {
            v->addWidget(field);
        }
        v->addWidget(m_messages[f]);
        return box;
    };
    auto rangeHint = [this](double lo, double hi) {
        auto* hint = new QLabel(tr("cm (%1–%2)").arg(QLocale().toString(lo, 'f', 0), QLocale().toString(hi, 'f', 0)),
                                this);
        return hint;
    };
    auto percentHint = [this](double lo, double hi) {
        return new QLabel(tr("% (%1–%2)").arg(QLocale().toString(lo, 'f', 0), QLocale().toString(hi, 'f', 0)), this);
    };
    upperArm->setPlaceholderText(tr("acromion to elbow"));
    forearm->setPlaceholderText(tr("elbow to wrist"));

    auto* form = new QFormLayout;
    form->addRow(tr("&Record number:"), withMessage(Field::RecordNumber, record));
    form->addRow(tr("&Family name:"), withMessage(Field::FamilyName, family));
    form->addRow(tr("&Given name:"), withMessage(Field::GivenName, given));
    form->addRow(tr("Date of &birth:"), withMessage(Field::DateOfBirth, birth));
    form->addRow(tr("Se&x:"), withMessage(Field::Sex, sex));
    form->addRow(tr("&Affected side:"), withMessage(Field::AffectedSide, affected));
    form->addRow(tr("&Dominant side:"), withMessage(Field::DominantSide, dominant));
    form->addRow(tr("D&iagnosis:"), withMessage(Field::Diagnosis, diagnosis));
    form->addRow(tr("&Onset:"), withMessage(Field::OnsetDate, onset));
    form->addRow(tr("Upper ar&m length:"),
                 withMessage(Field::UpperArmCm, upperArm,
                             rangeHint(PatientEditor::minUpperArmCm(), PatientEditor::maxUpperArmCm())));
    form->addRow(tr("Forearm leng&th:"),
                 withMessage(Field::ForearmCm, forearm,
                             rangeHint(PatientEditor::minForearmCm(), PatientEditor::maxForearmCm())));
    // The patient's own trunk-compensation levels (issue 10: per-patient
    // settings); empty fields stand for the workstation's, shown as placeholders.
    m_levelsHeading = new QLabel(this);
    m_levelsHeading->setObjectName(QStringLiteral("levelsHeading"));
    m_levelsHeading->setWordWrap(true);
    QFont headingFont = m_levelsHeading->font();
    headingFont.setBold(true);
    m_levelsHeading->setFont(headingFont);
    m_levelsHeading->setText(tr("Trunk-compensation levels (empty: the workstation's)"));
    form->addRow(m_levelsHeading);
    form->addRow(tr("&Caution level:"),
                 withMessage(Field::CautionCm, caution,
                             rangeHint(PatientEditor::minCautionCm(), PatientEditor::maxCautionCm())));
    form->addRow(tr("A&lert level:"),
                 withMessage(Field::AlertCm, alert, rangeHint(PatientEditor::minAlertCm(), PatientEditor::maxAlertCm())));
    form->addRow(tr("Alert when abo&ve it for:"),
                 withMessage(Field::AlertPercent, alertShare,
                             percentHint(PatientEditor::minAlertPercent(), PatientEditor::maxAlertPercent())));
    m_levelsSummary = new QLabel(this);
    m_levelsSummary->setObjectName(QStringLiteral("levelsSummary"));
    m_levelsSummary->setWordWrap(true);
    form->addRow(m_levelsSummary);
    form->addRow(tr("&Notes:"), withMessage(Field::Notes, notes));

    QUndoStack* stack = m_editor.undoStack();
    m_undoAction = stack->createUndoAction(this, tr("&Undo"));
    m_undoAction->setObjectName(QStringLiteral("actionUndo"));
    m_undoAction->setShortcuts({QKeySequence(QKeySequence::Undo)});
    m_redoAction = stack->createRedoAction(this, tr("Re&do"));
    m_redoAction->setObjectName(QStringLiteral("actionRedo"));
    m_redoAction->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    m_saveAction = new QAction(tr("&Save"), this);
    m_saveAction->setObjectName(QStringLiteral("actionSavePatient"));
    m_saveAction->setShortcut(QKeySequence::Save);
    m_saveAction->setStatusTip(tr("Save the patient record"));
    for (QAction* a : {m_undoAction, m_redoAction, m_saveAction}) {
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(a);
    }
    connect(m_saveAction, &QAction::triggered, this, [this] {
        if (m_editor.canSave()) m_editor.save();
    });

    auto* undoButton = new QToolButton(this);
    undoButton->setDefaultAction(m_undoAction);
    undoButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    auto* redoButton = new QToolButton(this);
    redoButton->setDefaultAction(m_redoAction);
    redoButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_save = new QPushButton(tr("&Save"), this);
    m_save->setObjectName(QStringLiteral("savePatient"));
    m_save->setToolTip(tr("Save the patient record (%1)").arg(QKeySequence(QKeySequence::Save).toString(QKeySequence::NativeText)));
    connect(m_save, &QPushButton::clicked, m_saveAction, &QAction::trigger);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("editorStatus"));
    m_status->setWordWrap(true);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(undoButton);
    buttons->addWidget(redoButton);
    buttons->addStretch(1);
    buttons->addWidget(m_save);
    // The fields scroll (title, status and buttons stay): with the
    // compensation levels the record is taller than the patient page of a
    // 1366×768 screen.
    auto* formHost = new QWidget(this);
    formHost->setObjectName(QStringLiteral("editorFields"));
    auto* formBox = new QVBoxLayout(formHost);
    formBox->setContentsMargins(0, 0, 0, 0);
    formBox->addLayout(form);
    formBox->addStretch(1);
    m_scroll = new QScrollArea(this);
    m_scroll->setObjectName(QStringLiteral("editorScroll"));
    m_scroll->setWidget(formHost);
    m_scroll->setWidgetResizable(true);
    m_scroll->setFrameShape(QFrame::NoFrame);
    m_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_title);
    layout->addWidget(m_scroll, 1);
    layout->addWidget(m_status);
    layout->addLayout(buttons);
    // Room for the longest messages next to the fields (Spanish), in font units.
    setMinimumWidth(fontMetrics().averageCharWidth() * 80);

    QWidget* order[] = {record, family, given, birth, sex, affected, dominant, diagnosis, onset, upperArm, forearm,
                        caution, alert, alertShare, notes, m_save};
    for (std::size_t i = 0; i + 1 < std::size(order); ++i) setTabOrder(order[i], order[i + 1]);

    connect(&m_editor, &PatientEditor::fieldChanged, this, &PatientEditorWidget::showValue);
    connect(&m_editor, &PatientEditor::stateChanged, this, &PatientEditorWidget::updateState);
    connect(&m_editor, &PatientEditor::loaded, this, [this] {
        for (auto& [field, widget] : m_fields) widget->setProperty("touched", false);
        updateState();
    });
    for (const auto& [field, widget] : m_fields) showValue(field, m_editor.value(field));
    updateState();
}

QWidget* PatientEditorWidget::fieldWidget(Field field) const { return m_fields.at(field); }
QLabel* PatientEditorWidget::messageLabel(Field field) const { return m_messages.at(field); }

bool PatientEditorWidget::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::ShortcutOverride) {
        // Ctrl+Z / Ctrl+Shift+Z go to the record's undo stack, not to the line
        // edit's own history: leave the override unaccepted so the action fires.
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo) ||
            key->keyCombination() == QKeyCombination(Qt::CTRL | Qt::SHIFT, Qt::Key_Z)) {
            m_editor.finishEdit();
            event->ignore();
            return true;
        }
    } else if (event->type() == QEvent::FocusOut) {
        m_editor.finishEdit();
        if (auto* w = qobject_cast<QWidget*>(watched)) {
            w->setProperty("touched", true);
            updateState();
        }
    }
    return QWidget::eventFilter(watched, event);
}

void PatientEditorWidget::showValue(Field field, const QVariant& value) {
    QWidget* w = m_fields.at(field);
    m_updating = true;
    if (auto* edit = qobject_cast<QLineEdit*>(w)) {
        if (edit->text() != value.toString()) edit->setText(value.toString());
    } else if (auto* dateEdit = qobject_cast<QDateEdit*>(w)) {
        const QDate d = value.toDate();
        dateEdit->setDate(d.isValid() ? d : kUnknownDate);
    } else if (auto* combo = qobject_cast<QComboBox*>(w)) {
        const int i = combo->findData(value.toString());
        combo->setCurrentIndex(i >= 0 ? i : combo->findData(QStringLiteral("unknown")));
    } else if (auto* text = qobject_cast<QPlainTextEdit*>(w)) {
        if (text->toPlainText() != value.toString()) text->setPlainText(value.toString());
    }
    m_updating = false;
    if (m_editor.undoStack()->index() > 0 || m_editor.undoStack()->canRedo()) w->setProperty("touched", true);
}

void PatientEditorWidget::updateState() {
    const auto problems = m_editor.problems();
    for (const auto& [field, label] : m_messages) {
        const auto it = problems.find(field);
        const QString text = it == problems.end() ? QString() : it->second;
        const QVariant v = m_editor.value(field);
        const bool empty = v.typeId() == QMetaType::QDate ? !v.toDate().isValid() : v.toString().trimmed().isEmpty();
        // A required field still empty in a new record is a hint in the status
        // line, not an error under the field, until the user has been there.
        const bool show = !text.isEmpty() && (!m_editor.isNew() || !empty || m_fields.at(field)->property("touched").toBool());
        label->setText(show ? text : QString());
        label->setVisible(show);
    }
    m_save->setEnabled(m_editor.canSave());
    m_saveAction->setEnabled(m_editor.canSave());

    const db::Patient p = m_editor.draft();
    m_title->setText(m_editor.isNew() ? tr("New patient")
                                      : tr("%1, %2 — record %3").arg(p.familyName, p.givenName, p.recordNumber));
    QString status;
    if (!m_editor.saveError().isEmpty()) {
        status = m_editor.saveError();
    } else if (m_editor.isNew() && (m_editor.value(Field::RecordNumber).toString().trimmed().isEmpty() ||
                                    m_editor.value(Field::FamilyName).toString().trimmed().isEmpty())) {
        status = tr("Enter at least the record number and the family name.");
    } else if (!problems.empty()) {
        status = tr("Correct the marked fields to save.");
    } else if (m_editor.isModified()) {
        status = tr("Unsaved changes.");
    } else if (!m_editor.isNew()) {
        status = tr("Saved.");
    }
    m_status->setText(status);
    updateLevels();
    m_status->setStyleSheet(m_editor.saveError().isEmpty() ? QString() : QStringLiteral("color: #b00020;"));
}

void PatientEditorWidget::updateLevels() {
    const QLocale locale;
    const auto cm = [&locale](double m) { return locale.toString(m * 100.0, 'f', 1); };
    const CompensationLevels& ws = m_editor.workstationLevels();
    static_cast<QLineEdit*>(m_fields.at(Field::CautionCm))->setPlaceholderText(tr("workstation: %1").arg(cm(ws.cautionM)));
    static_cast<QLineEdit*>(m_fields.at(Field::AlertCm))->setPlaceholderText(tr("workstation: %1").arg(cm(ws.alertM)));
    static_cast<QLineEdit*>(m_fields.at(Field::AlertPercent))
        ->setPlaceholderText(tr("workstation: %1").arg(locale.toString(ws.alertFraction * 100.0, 'f', 0)));
    const EffectiveCompensationLevels e = m_editor.effectiveLevels();
    const auto from = [](bool patient) { return patient ? tr("this patient") : tr("workstation"); };
    // clinical-reference.md: the caution tier is a therapist's choice, not
    // evidence-based for stroke; the alert rule is Passon et al. 2020.
    m_levelsSummary->setText(tr("Sessions of this patient use: caution %1 cm (%2), alert %3 cm (%4) for more than "
                                "%5 % of a movement (%6). The caution tier is not evidence-based for stroke.")
                                 .arg(cm(e.levels.cautionM), from(e.cautionFromPatient), cm(e.levels.alertM),
                                      from(e.alertFromPatient),
                                      locale.toString(e.levels.alertFraction * 100.0, 'f', 0),
                                      from(e.fractionFromPatient)));
}

// --- SessionHistoryWidget ---------------------------------------------------------------------------

SessionHistoryWidget::SessionHistoryWidget(db::Repository& repository, QWidget* parent)
    : QWidget(parent), m_model(new db::SessionHistoryModel(repository, this)) {
    setObjectName(QStringLiteral("sessionHistoryWidget"));
    m_title = new QLabel(this);
    m_title->setObjectName(QStringLiteral("historyTitle"));
    m_table = makeTable(this);
    m_table->setObjectName(QStringLiteral("sessionTable"));
    m_table->setAccessibleName(tr("Sessions"));
    auto* display = new SessionHistoryDisplay(this);
    display->setSourceModel(m_model);
    m_table->setModel(display);
    m_table->hideColumn(db::SessionHistoryModel::RecordingFolder);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_empty = new QLabel(this);
    m_empty->setObjectName(QStringLiteral("historyEmpty"));
    m_empty->setWordWrap(true);
    m_empty->setAlignment(Qt::AlignCenter);
    m_open = new QPushButton(tr("&Open summary"), this);
    m_open->setObjectName(QStringLiteral("openSession"));
    m_open->setToolTip(tr("Show the results of the selected session (Enter)"));

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(m_open);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_title);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_empty, 1);
    layout->addLayout(buttons);

    connect(m_table, &QTableView::activated, this, [this](const QModelIndex&) { activateCurrent(); });
    connect(m_open, &QPushButton::clicked, this, &SessionHistoryWidget::activateCurrent);
    connect(m_model, &QAbstractItemModel::modelReset, this, &SessionHistoryWidget::updateState);
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &SessionHistoryWidget::updateState);
    updateState();
}

void SessionHistoryWidget::setPatient(qint64 patientId, const QString& patientName) {
    m_title->setText(patientId == 0 ? QString()
                                    : (patientName.isEmpty() ? tr("Sessions") : tr("Sessions of %1").arg(patientName)));
    m_model->setPatient(patientId);
    if (m_model->rowCount() > 0) m_table->selectRow(0);
    updateState();
}

void SessionHistoryWidget::refresh() {
    m_model->refresh();
    updateState();
}

bool SessionHistoryWidget::showsEmptyState() const { return m_empty->isVisibleTo(this); }

void SessionHistoryWidget::updateState() {
    const bool any = m_model->rowCount() > 0;
    m_table->setVisible(any);
    m_empty->setVisible(!any);
    m_empty->setText(m_model->patientId() == 0 ? tr("Choose a patient to see their sessions.")
                                               : tr("No sessions yet for this patient."));
    m_open->setEnabled(any && m_table->selectionModel()->currentIndex().isValid());
}

void SessionHistoryWidget::activateCurrent() {
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    if (!current.isValid()) return;
    emit sessionActivated(m_model->data(m_model->index(current.row(), 0), db::kIdRole).toLongLong());
}

}  // namespace armrehab::ui

#include "patient_widgets.moc"
