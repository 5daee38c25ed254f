// Files are never lost: a child process (save_child) saves a large project over and over,
// alternating two versions, and is killed with SIGKILL at random moments, many times.
// After every kill the file on disk must be byte for byte one of the two versions, and
// load. The kill times are spread over whole save cycles, and the child's own log says
// how many kills landed inside a save; the test requires that most did, so it cannot pass
// by killing between saves only.
#include "core/io/project_file.h"
#include "core/io/project_format.h"
#include "reliability/large_project.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <random>

using namespace paynter;

namespace {

constexpr int kKills = 200;

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestKillDuringSave : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void fileIsAlwaysTheOldOrTheNewVersion()
    {
        const QByteArray versions[2]
            = { io::writeProject(test::largeProject(0)), io::writeProject(test::largeProject(1)) };
        QVERIFY(versions[0] != versions[1]);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("large.bgproj"));

        QVERIFY(io::saveProjectFile(test::largeProject(0), path).empty());
        // How long one save cycle of the child takes here, measured on a child itself (its
        // saves include the sync to disk, which a save of ours may not predict): from its
        // "ready" to its third "end". The kills are spread over 2.5 cycles after "ready", so
        // most land inside the first or second save and some after a completed one.
        qint64 cycleMicroseconds = 0;
        {
            QProcess child;
            child.start(QStringLiteral(PAYNTER_SAVE_CHILD_PATH), { path, QStringLiteral("0") });
            QVERIFY2(child.waitForStarted(), qPrintable(child.errorString()));
            QByteArray log;
            QElapsedTimer timer;
            while (!log.contains("end 2\n") && child.waitForReadyRead(60000)) {
                log += child.readAllStandardOutput();
                if (log.contains("ready\n") && !timer.isValid())
                    timer.start();
            }
            QVERIFY2(
                log.contains("end 2\n"), qPrintable(QString::fromLocal8Bit(child.readAllStandardError())));
            cycleMicroseconds = std::max<qint64>(1000, timer.nsecsElapsed() / 3000);
            child.kill();
            QVERIFY(child.waitForFinished(60000));
        }
        for (const QString& name : QDir(dir.path()).entryList(QDir::Files | QDir::Hidden))
            QFile::remove(dir.filePath(name));
        QVERIFY(io::saveProjectFile(test::largeProject(0), path).empty());
        qInfo("project file of %lld bytes; one save cycle of the child takes %lld us here",
            static_cast<long long>(versions[0].size()), static_cast<long long>(cycleMicroseconds));

        std::mt19937 rng(7);
        std::uniform_int_distribution<qint64> delay(0, cycleMicroseconds * 5 / 2);
        int insideSave = 0, keptOld = 0, gotNew = 0, loaded = 0;
        long completedSaves = 0;
        int current = 0; // the version on disk before this child starts
        for (int kill = 0; kill < kKills; ++kill) {
            QProcess child;
            child.setProcessChannelMode(QProcess::SeparateChannels);
            child.start(QStringLiteral(PAYNTER_SAVE_CHILD_PATH), { path, QString::number(1 - current) });
            QVERIFY2(child.waitForStarted(), qPrintable(child.errorString()));
            QByteArray log;
            while (!log.contains("ready\n") && child.waitForReadyRead(60000))
                log += child.readAllStandardOutput();
            QVERIFY2(
                log.contains("ready\n"), qPrintable(QString::fromLocal8Bit(child.readAllStandardError())));
            QThread::usleep(static_cast<unsigned long>(delay(rng)));
            child.kill(); // SIGKILL
            QVERIFY(child.waitForFinished(60000));
            QCOMPARE(child.exitStatus(), QProcess::CrashExit);
            log += child.readAllStandardOutput();

            // The child's log says where the kill landed: after "end n" save n is complete,
            // after "begin n" save n was under way, so either it or the one before holds.
            const QList<QByteArray> lines = log.trimmed().split('\n');
            const QByteArray last = lines.back();
            const bool interrupted = last.startsWith("begin");
            insideSave += interrupted ? 1 : 0;
            const long saves = std::count_if(
                lines.begin(), lines.end(), [](const QByteArray& l) { return l.startsWith("end"); });
            completedSaves += saves;
            const int first = 1 - current;
            const auto versionOfSave
                = [&](long n) { return n < 0 ? current : static_cast<int>((first + n) % 2); };
            const int complete = versionOfSave(saves - 1);

            const QByteArray onDisk = readAll(path);
            int found = -1;
            for (int v = 0; v < 2; ++v)
                if (onDisk == versions[v])
                    found = v;
            QVERIFY2(found >= 0,
                qPrintable(QStringLiteral("kill %1: the file is neither version (%2 bytes)")
                               .arg(kill)
                               .arg(onDisk.size())));
            if (!interrupted)
                QCOMPARE(found, complete);
            else
                (found == complete ? keptOld : gotNew) += 1;
            current = found;
            if (kill % 10 == 0) {
                const auto project = io::loadProjectFile(path);
                QVERIFY2(project.ok(), qPrintable(project.errorText()));
                QVERIFY(project.value() == test::largeProject(current));
                ++loaded;
            }
            // Whatever a killed save leaves besides the file must not block the next one.
            for (const QString& name : QDir(dir.path()).entryList(QDir::Files | QDir::Hidden))
                if (name != QStringLiteral("large.bgproj"))
                    QFile::remove(dir.filePath(name));
        }
        qInfo("%d SIGKILLs survived, %d of them inside a save (which left the old version %d times and the "
              "new one, already renamed into place, %d times); %ld saves completed between kills; %d loads "
              "checked",
            kKills, insideSave, keptOld, gotNew, completedSaves, loaded);
        QVERIFY2(insideSave >= kKills / 2, "too few kills landed inside a save to prove anything");
        QVERIFY(completedSaves > 0);
    }
};

QTEST_GUILESS_MAIN(TestKillDuringSave)
#include "test_kill_during_save.moc"
