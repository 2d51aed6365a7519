// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/report/report_printing.h"

#include <QFileInfo>
#include <QMessageBox>
#include <QPrintPreviewDialog>
#include <QPrinter>

#include <stdexcept>

namespace armrehab::ui {

void printReport(const ReportRenderer& report, QPrinter& printer) {
    printer.setDocName(report.title());
    printer.setCreator(QStringLiteral("ArmRehab"));
    report.renderOnConfiguredDevice(printer);
}

void exportReportPdf(const ReportRenderer& report, const QString& fileName) {
    QPrinter printer(QPrinter::HighResolution);
    printer.setOutputFormat(QPrinter::PdfFormat);
    printer.setResolution(300);  // as armrehab-cli's QPdfWriter: the same PDF from both
    printer.setOutputFileName(fileName);
    printer.setPdfVersion(QPagedPaintDevice::PdfVersion_A1b);
    printer.setPageLayout(QPageLayout(report.options().pageSize, QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
    printReport(report, printer);
    if (!QFileInfo(fileName).exists() || QFileInfo(fileName).size() == 0)
        throw std::runtime_error((fileName + QStringLiteral(": cannot write the report")).toStdString());
}

int previewReport(const ReportRenderer& report, QWidget* parent) {
    QPrinter printer(QPrinter::HighResolution);
    printer.setPageLayout(QPageLayout(report.options().pageSize, QPageLayout::Portrait, QMarginsF(10, 10, 10, 10),
                                      QPageLayout::Millimeter));
    QPrintPreviewDialog dialog(&printer, parent);
    dialog.setWindowTitle(report.title());
    QObject::connect(&dialog, &QPrintPreviewDialog::paintRequested, &dialog, [&report, &dialog](QPrinter* p) {
        try {
            printReport(report, *p);
        } catch (const std::exception& e) {
            QMessageBox::warning(&dialog, dialog.windowTitle(), QString::fromUtf8(e.what()));
        }
    });
    return dialog.exec();
}

}  // namespace armrehab::ui
