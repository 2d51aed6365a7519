// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The GUI's side of the printed report: print preview (QPrintPreviewDialog),
// printing and PDF export with a QPrinter. The pages come from the same
// ReportRenderer as `armrehab-cli report`.

#include "ui/report/report_renderer.h"

#include <QString>

class QPrinter;
class QWidget;

namespace armrehab::ui {

/// Paints the report on `printer` as the print dialog configured it (paper
/// size, margins; the report keeps its own margins inside the printable
/// area). The handler of QPrintPreviewDialog::paintRequested.
/// @throws std::runtime_error when the printer cannot be painted on.
void printReport(const ReportRenderer& report, QPrinter& printer);

/// Writes the report as PDF through a QPrinter (PdfFormat, the options'
/// paper size, no margins): what the GUI's "Export PDF…" does.
/// @throws std::runtime_error naming the file.
void exportReportPdf(const ReportRenderer& report, const QString& fileName);

/// Opens the print preview (modal) for the report; the user prints from it.
/// Returns QDialog::Accepted when something was printed.
int previewReport(const ReportRenderer& report, QWidget* parent);

}  // namespace armrehab::ui
