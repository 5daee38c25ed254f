// Helper process for test_kill_during_save: saves a large project to the given path over
// and over, alternating between its two versions, until it is killed. It reports each save
// on stdout ("begin N" before, "end N" after) so the test knows where the kill landed.
#include "core/io/project_file.h"
#include "large_project.h"

#include <QCoreApplication>

#include <cstdio>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() != 3) {
        std::fprintf(stderr, "usage: save_child PATH FIRST_VERSION\n");
        return 2;
    }
    const QString path = args.at(1);
    const int first = args.at(2).toInt();
    const paynter::Project versions[2] = { paynter::test::largeProject(0), paynter::test::largeProject(1) };
    std::fputs("ready\n", stdout);
    std::fflush(stdout);
    for (long n = 0;; ++n) {
        std::fprintf(stdout, "begin %ld\n", n);
        std::fflush(stdout);
        const paynter::Diagnostics errors = paynter::io::saveProjectFile(versions[(first + n) % 2], path);
        if (errors.hasErrors()) {
            std::fprintf(stderr, "%s\n", qPrintable(errors.toString()));
            return 1;
        }
        std::fprintf(stdout, "end %ld\n", n);
        std::fflush(stdout);
    }
}
