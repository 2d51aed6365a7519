// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The printed progress report (issue 14), painted with QPainter on any
// QPagedPaintDevice: QPdfWriter (armrehab-cli report, writePdf()) or the
// QPrinter of the GUI's print preview. Qt Gui only, so the command-line tool
// needs no Qt Widgets; the charts are drawn here from the same ProgressData
// the history view shows.
//
// Content: clinic and patient header, period, the session table, one ROM
// chart per joint (free and trunk-restrained series, unaffected side,
// normative band, baseline ± MDC band), the change against baseline with the
// MDC, compensation per session and per target direction, Fugl-Meyer
// scores, the therapist's notes and a signature line. Every page has a header
// (clinic, patient) and a footer (record number, period, "Page N of M").
//
// Geometry is in PostScript points (1/72 in) from the top-left corner of the
// paper; layout() returns the boxes of every chart so tests can find them in
// a rasterised page.

#include "ui/history/progress_data.h"

#include <QColor>
#include <QCoreApplication>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QRectF>
#include <QString>

#include <functional>
#include <vector>

class QPainter;
class QPagedPaintDevice;

namespace armrehab::ui {

struct ReportOptions {
    QString clinicName;       ///< first line of the header; empty = "ArmRehab"
    QString therapistNotes;   ///< printed in the notes box (may be several paragraphs)
    QLocale locale;           ///< dates and numbers (texts follow the installed translator)
    QPageSize pageSize = QPageSize(QPageSize::A4);  ///< A4 or Letter (any size works)
    QDate generatedOn;        ///< "Generated on"; invalid = today
};

/// What a box of the layout holds.
enum class ReportBoxKind { RomChart, CompensationChart, CompensationMap, FuglMeyerChart, SessionTable, NotesBox };

struct ReportBox {
    int page = 0;  ///< 0-based
    ReportBoxKind kind = ReportBoxKind::RomChart;
    int joint = -1;  ///< RomChart: 0..4
    QRectF rectPt;   ///< the chart's frame, points from the paper's top-left
    QRectF plotPt;   ///< the data area inside the frame (axes excluded)
};

struct ReportLayout {
    int pageCount = 0;
    QSizeF pageSizePt;
    std::vector<ReportBox> boxes;
};

/// Colours of the report's series (tests look for them in the plots).
struct ReportColours {
    static QColor free() { return {0x1F, 0x5F, 0xBF}; }        ///< blue, solid
    static QColor restrained() { return {0xD9, 0x6A, 0x00}; }  ///< orange, dashed
    static QColor unaffected() { return {0x55, 0x55, 0x55}; }  ///< grey, dotted
    static QColor band() { return {0xCF, 0xE8, 0xCF}; }        ///< normative band, light green
    static QColor mdc() { return {0xE6, 0xE0, 0xF5}; }         ///< baseline ± MDC, light violet
    static QColor bars() { return {0xB0, 0x00, 0x20}; }        ///< compensation bars (alerts darker)
    static QColor fma() { return {0x2E, 0x7D, 0x32}; }         ///< Fugl-Meyer line, green
};

class ReportRenderer {
    Q_DECLARE_TR_FUNCTIONS(armrehab::ui::ReportRenderer)
public:
    ReportRenderer(ProgressData data, ReportOptions options);

    /// Pages and chart boxes for the options' page size (portrait).
    [[nodiscard]] ReportLayout layout() const;
    /// Sets the device's page layout (options' size, portrait, no margins:
    /// the report keeps its own) and paints every page.
    /// @throws std::runtime_error when the device cannot be painted on.
    void render(QPagedPaintDevice& device) const;
    /// Paints on a device whose page layout is already set (the GUI's
    /// QPrinter from the print dialog): paper size taken from the device.
    void renderOnConfiguredDevice(QPagedPaintDevice& device) const;
    /// Writes a PDF (QPdfWriter, 300 dpi, title and creator set).
    /// @throws std::runtime_error naming the file when it cannot be written.
    void writePdf(const QString& fileName) const;

    [[nodiscard]] const ProgressData& data() const { return m_data; }
    [[nodiscard]] const ReportOptions& options() const { return m_options; }
    /// The report's document title, e.g. "Progress report — García, José".
    [[nodiscard]] QString title() const;

private:
    struct Block;
    struct Placed;
    std::vector<Block> blocks(double contentWidth) const;
    std::vector<std::vector<Placed>> place(const QSizeF& pagePt, const std::vector<Block>& all) const;
    void paintAll(QPainter& painter, const QSizeF& pagePt, QPagedPaintDevice& device) const;

    ProgressData m_data;
    ReportOptions m_options;
};

/// The page size named "a4" or "letter" (case-insensitive). @throws std::invalid_argument otherwise.
QPageSize reportPageSize(const QString& name);

}  // namespace armrehab::ui
