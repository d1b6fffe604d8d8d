// A hand-made band for tests of what is derived from a band: 0.6 m in 1 s
// (0.6 m/s), then 0.2 m in 1 s turning 0.5 rad.
#ifndef TEBVS_TEST_HAND_BAND_H_
#define TEBVS_TEST_HAND_BAND_H_

#include "core/band.h"

namespace tebvs_test {

inline tebvs::Band HandBand() {
  tebvs::Band b;
  b.poses() = {tebvs::Pose2(0, 0, 0), tebvs::Pose2(0.6, 0, 0),
               tebvs::Pose2(0.8, 0, 0.5)};
  b.dts() = {1.0, 1.0};
  return b;
}

}  // namespace tebvs_test

#endif  // TEBVS_TEST_HAND_BAND_H_
