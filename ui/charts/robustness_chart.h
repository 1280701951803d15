// The figures of a robustness measurement (leggen/run/robustness.h): F per group of drawn worlds
// as box plots, and F against a perturbation's drawn size.
#pragma once

#include <QString>

#include <string>
#include <vector>

#include "leggen/run/robustness.h"

class QChart;

namespace leggen::ui {

/// A group's name short enough for a category axis under a dozen boxes ("motor_torque": "torque").
QString shortGroupName(const std::string& group);
/// A label as part of a figure's file name: letters, digits, '-' and '_' kept, anything else '_'.
std::string figureNamePart(const std::string& label);

/// The labels of `subjects`, in their first order.
std::vector<std::string> robustnessLabels(const std::vector<RobustnessSubject>& subjects);

/// Box plots of F, one box per group (nominal, each kind, all), of the walks of the subjects
/// labelled `label` (all of them pooled).
QChart* createRobustnessBoxChart(const std::vector<RobustnessSubject>& subjects,
                                 const std::vector<RobustnessWalk>& walks, const std::string& label,
                                 const QString& title);

/// F against the drawn size of `kind`, over the walks varying that kind alone, one colour per
/// label.
QChart* createPerturbationSizeChart(const std::vector<RobustnessSubject>& subjects,
                                    const std::vector<RobustnessWalk>& walks, PerturbationKind kind,
                                    const QString& title);

}  // namespace leggen::ui
