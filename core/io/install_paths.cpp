#include "core/io/install_paths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

// PAYNTER_BIN_TO_DATA ("../share/paynter"), PAYNTER_SOURCE_LIBRARY_DIR and
// PAYNTER_SOURCE_PROJECTS_DIR come from core/CMakeLists.txt.

namespace paynter::io {

QString installedDataDirectory()
{
    if (!QCoreApplication::instance())
        return {};
    const QString data = QDir::cleanPath(
        QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral(PAYNTER_BIN_TO_DATA)));
    return QFileInfo(data).isDir() ? data : QString();
}

QString shippedLibraryDirectory()
{
    const QString data = installedDataDirectory();
    return data.isEmpty() ? QStringLiteral(PAYNTER_SOURCE_LIBRARY_DIR) : data + QStringLiteral("/library");
}

QString shippedProjectsDirectory()
{
    const QString data = installedDataDirectory();
    return data.isEmpty() ? QStringLiteral(PAYNTER_SOURCE_PROJECTS_DIR) : data + QStringLiteral("/projects");
}

} // namespace paynter::io
