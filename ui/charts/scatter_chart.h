// Instability against distance (the paper's "a scatter of instability against distance").
#pragma once

#include <QString>

#include <optional>
#include <vector>

class QChart;

namespace leggen {
struct BatchReport;
}

namespace leggen::ui {

struct WalkPoint {
  double distance;     ///< D, m
  double instability;  ///< G, rad/s
  int group;           ///< generation (or experiment index), for the colour
};

/// Where group `group` of `groups` goes when they are drawn in `buckets` bunches (consecutive
/// groups, one colour and one legend entry each): the bunch, and its first and last group.
struct GroupBucket {
  int index, first, last;
};
GroupBucket groupBucket(int group, int groups, int buckets);

/// Every point coloured by its group along a ramp (groups bucketed into at most 8 legend entries
/// named with `groupName` ranges, e.g. "generation 0–12"); `highlight`, if given, drawn as a
/// large star (the champion).
QChart* createScatterChart(const std::vector<WalkPoint>& points, const QString& groupName,
                           const QString& title, std::optional<WalkPoint> highlight = {});

/// Points coloured by category (e.g. one experiment each), with the given category names.
QChart* createCategoryScatterChart(const std::vector<WalkPoint>& points,
                                   const std::vector<QString>& categories, const QString& title);

/// The champions of every run of a batch, G against D, one colour per experiment (its label).
QChart* createChampionsChart(const BatchReport& report, const QString& title);

}  // namespace leggen::ui
