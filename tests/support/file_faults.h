#pragma once
// Real file-system faults for tests of saving: a folder that cannot be written, a disk that
// is full. Each fault is made the strongest way the process is allowed to (as root,
// permission bits are ignored, so an immutable flag or a tiny tmpfs is used), and says
// which way it used so that a test never passes by not having faulted anything.
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

#include <csignal>
#include <fcntl.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <unistd.h>

namespace paynter::test {

inline bool canCreateFileIn(const QString& folder)
{
    QFile probe(folder + QStringLiteral("/.probe"));
    if (!probe.open(QIODevice::WriteOnly))
        return false;
    probe.close();
    probe.remove();
    return true;
}

// Makes an existing folder unwritable for as long as it lives: permission bits first, the
// immutable attribute if the process ignores those (root).
class ReadOnlyFolder {
public:
    explicit ReadOnlyFolder(const QString& folder)
        : m_folder(folder)
    {
        QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner);
        if (!canCreateFileIn(folder)) {
            m_how = QStringLiteral("permissions");
            return;
        }
        m_fd = ::open(QFile::encodeName(folder).constData(), O_RDONLY | O_DIRECTORY);
        int flags = 0;
        if (m_fd >= 0 && ::ioctl(m_fd, FS_IOC_GETFLAGS, &flags) == 0) {
            flags |= FS_IMMUTABLE_FL;
            m_immutable = ::ioctl(m_fd, FS_IOC_SETFLAGS, &flags) == 0;
        }
        if (m_immutable && !canCreateFileIn(folder))
            m_how = QStringLiteral("immutable attribute");
    }
    ~ReadOnlyFolder()
    {
        int flags = 0;
        if (m_immutable && ::ioctl(m_fd, FS_IOC_GETFLAGS, &flags) == 0) {
            flags &= ~FS_IMMUTABLE_FL;
            ::ioctl(m_fd, FS_IOC_SETFLAGS, &flags);
        }
        if (m_fd >= 0)
            ::close(m_fd);
        QFile::setPermissions(
            m_folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    }
    ReadOnlyFolder(const ReadOnlyFolder&) = delete;
    ReadOnlyFolder& operator=(const ReadOnlyFolder&) = delete;

    bool active() const { return !m_how.isEmpty(); }
    const QString& how() const { return m_how; }

private:
    QString m_folder;
    QString m_how;
    int m_fd = -1;
    bool m_immutable = false;
};

// A full disk. As root: a tmpfs of `bytes` mounted on a fresh folder, so writes fail with
// ENOSPC exactly as on a full disk. Otherwise: a file-size limit (RLIMIT_FSIZE, SIGXFSZ
// ignored) on the whole process, so writes past `bytes` fail with EFBIG; the limit is
// lifted when this object dies. folder() is where files must be written to hit the fault.
class FullDisk {
public:
    explicit FullDisk(qint64 bytes)
    {
        m_folder = m_parent.filePath(QStringLiteral("disk"));
        QDir().mkpath(m_folder);
        const QByteArray options = "size=" + QByteArray::number(bytes);
        if (::mount("tmpfs", QFile::encodeName(m_folder).constData(), "tmpfs", 0, options.constData()) == 0) {
            m_mounted = true;
            m_how = QStringLiteral("tmpfs of %1 bytes").arg(bytes);
            return;
        }
        if (::getrlimit(RLIMIT_FSIZE, &m_oldLimit) == 0) {
            m_oldHandler = std::signal(SIGXFSZ, SIG_IGN);
            rlimit limit = m_oldLimit;
            limit.rlim_cur = static_cast<rlim_t>(bytes);
            if (::setrlimit(RLIMIT_FSIZE, &limit) == 0) {
                m_limited = true;
                m_how = QStringLiteral("file size limit of %1 bytes").arg(bytes);
            }
        }
    }
    ~FullDisk()
    {
        if (m_mounted)
            ::umount2(QFile::encodeName(m_folder).constData(), MNT_DETACH);
        if (m_limited) {
            ::setrlimit(RLIMIT_FSIZE, &m_oldLimit);
            std::signal(SIGXFSZ, m_oldHandler);
        }
    }
    FullDisk(const FullDisk&) = delete;
    FullDisk& operator=(const FullDisk&) = delete;

    bool active() const { return !m_how.isEmpty(); }
    const QString& how() const { return m_how; }
    QString folder() const { return m_folder; }

private:
    QTemporaryDir m_parent;
    QString m_folder;
    QString m_how;
    bool m_mounted = false;
    bool m_limited = false;
    rlimit m_oldLimit {};
    void (*m_oldHandler)(int) = SIG_DFL;
};

} // namespace paynter::test
