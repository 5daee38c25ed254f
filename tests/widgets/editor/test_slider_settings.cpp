// The arithmetic of a parameter slider and its entry in the project's ui section: the
// default range is +-50 % written as a person would, the track maps linearly or by the
// logarithm both ways, a value is written with the digits one step needs, plain numbers are
// told from formulas, and the ui section keeps every other key when sliders come and go.
#include "widgets/editor/slider_settings.h"

#include <QJsonArray>
#include <QTest>

#include <cmath>

using paynter::widgets::SliderSetting;

class TestSliderSettings : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void defaultRange()
    {
        const SliderSetting s = SliderSetting::around(QStringLiteral("t_h"), 0.8);
        QCOMPARE(s.minimum, 0.4);
        QVERIFY(s.maximum == 1.2); // exactly, not 1.2000000000000002
        QVERIFY(!s.logScale);
        const SliderSetting negative = SliderSetting::around(QStringLiteral("x"), -2.0);
        QVERIFY(negative.minimum == -3.0 && negative.maximum == -1.0);
        const SliderSetting zero = SliderSetting::around(QStringLiteral("x"), 0.0);
        QVERIFY(zero.minimum == 0.0 && zero.maximum == 1.0 && zero.isValid());
    }

    void trackBothWays()
    {
        const SliderSetting linear { QStringLiteral("k"), 100.0, 300.0, false };
        QCOMPARE(linear.valueAt(0), 100.0);
        QCOMPARE(linear.valueAt(500), 200.0);
        QVERIFY(linear.valueAt(SliderSetting::kSteps) == 300.0);
        QCOMPARE(linear.positionOf(200.0), 500);
        QCOMPARE(linear.positionOf(1e9), SliderSetting::kSteps); // clamped
        QCOMPARE(linear.positionOf(-1e9), 0);
        const SliderSetting log { QStringLiteral("E"), 1.0, 1000.0, true };
        QVERIFY(log.isValid());
        QVERIFY(std::abs(log.valueAt(500) - std::sqrt(1000.0)) < 1e-9);
        QCOMPARE(log.positionOf(10.0), 333);
        QVERIFY(!SliderSetting({ QStringLiteral("E"), 0.0, 10.0, true }).isValid()); // log needs > 0
        QVERIFY(!SliderSetting({ QStringLiteral("E"), 2.0, 1.0, false }).isValid());
    }

    void digitsOfOneStep()
    {
        const SliderSetting s { QStringLiteral("t_h"), 0.4, 1.2, false }; // a step is 0.0008
        QCOMPARE(s.text(s.valueAt(0)), QStringLiteral("0.4"));
        QCOMPARE(s.text(s.valueAt(1)), QStringLiteral("0.4008"));
        QCOMPARE(s.text(s.valueAt(271)), QStringLiteral("0.6168"));
        // Neighbouring steps never read the same.
        for (int p = 0; p < SliderSetting::kSteps; ++p)
            QVERIFY2(s.text(s.valueAt(p)) != s.text(s.valueAt(p + 1)), qPrintable(s.text(s.valueAt(p))));
        const SliderSetting log { QStringLiteral("E"), 1.0, 1e6, true };
        for (int p = 0; p < SliderSetting::kSteps; ++p)
            QVERIFY(log.text(log.valueAt(p)) != log.text(log.valueAt(p + 1)));
    }

    void plainNumbers()
    {
        QCOMPARE(paynter::widgets::plainNumber(QStringLiteral(" 0.8 ")), std::optional<double>(0.8));
        QCOMPARE(paynter::widgets::plainNumber(QStringLiteral("-2e-3")), std::optional<double>(-2e-3));
        QVERIFY(!paynter::widgets::plainNumber(QStringLiteral("R*C")));
        QVERIFY(!paynter::widgets::plainNumber(QStringLiteral("1/k")));
        QVERIFY(!paynter::widgets::plainNumber(QStringLiteral("inf")));
        QVERIFY(!paynter::widgets::plainNumber(QString()));
    }

    void uiSection()
    {
        const QJsonObject ui { { QStringLiteral("zoom"), 1.5 } };
        const std::vector<SliderSetting> sliders { { QStringLiteral("t_h"), 0.4, 1.2, false },
            { QStringLiteral("E"), 10.0, 100.0, true } };
        const QJsonObject with = paynter::widgets::withSliders(ui, sliders);
        QCOMPARE(with.value(QStringLiteral("zoom")).toDouble(), 1.5);
        QCOMPARE(with.value(QStringLiteral("sliders")).toArray().size(), 2);
        QVERIFY(paynter::widgets::slidersOf(with) == sliders);
        QCOMPARE(paynter::widgets::withSliders(with, {}), ui); // none: the key goes
        // Entries edited by hand into nonsense are left out.
        QJsonObject broken = with;
        broken.insert(QStringLiteral("sliders"),
            QJsonArray { QJsonObject { { QStringLiteral("parameter"), QStringLiteral("x") },
                             { QStringLiteral("min"), 5 }, { QStringLiteral("max"), 1 } },
                QJsonObject { { QStringLiteral("min"), 0 }, { QStringLiteral("max"), 1 } } });
        QVERIFY(paynter::widgets::slidersOf(broken).empty());
    }

    void renames()
    {
        const std::vector<SliderSetting> sliders { { QStringLiteral("C"), 1, 2, false },
            { QStringLiteral("C1.C"), 1, 2, false }, { QStringLiteral("C1x.C"), 1, 2, false } };
        const QJsonObject ui = paynter::widgets::withSliders({}, sliders);
        const auto parameter = paynter::widgets::slidersOf(
            paynter::widgets::withRenamedSliders(ui, QStringLiteral("C"), QStringLiteral("Cap"), false));
        QCOMPARE(parameter[0].parameter, QStringLiteral("Cap"));
        QCOMPARE(
            parameter[1].parameter, QStringLiteral("C1.C")); // an element's parameter is not the global C
        const auto element = paynter::widgets::slidersOf(
            paynter::widgets::withRenamedSliders(ui, QStringLiteral("C1"), QStringLiteral("cap"), true));
        QCOMPARE(element[0].parameter, QStringLiteral("C"));
        QCOMPARE(element[1].parameter, QStringLiteral("cap.C"));
        QCOMPARE(element[2].parameter, QStringLiteral("C1x.C")); // another element whose name starts alike
        const QJsonObject none { { QStringLiteral("zoom"), 2 } };
        QCOMPARE(paynter::widgets::withRenamedSliders(none, QStringLiteral("C"), QStringLiteral("D"), false),
            none);
    }
};

QTEST_MAIN(TestSliderSettings)
#include "test_slider_settings.moc"
