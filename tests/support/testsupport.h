#pragma once
// Shared helpers for Paynter's Qt tests.
#include <QFile>
#include <QString>
#include <cmath>

namespace paynter::test {

inline QString sourcePath(const QString& relative)
{
    return QStringLiteral(PAYNTER_SOURCE_DIR "/") + relative;
}

// Writes `bytes` to `path` (a project or data file a test makes); false if it cannot.
inline bool writeFile(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

inline bool closeRelative(double actual, double expected, double relTol, double absTol = 0.0)
{
    return std::abs(actual - expected) <= absTol + relTol * std::abs(expected);
}

} // namespace paynter::test
