// The consumer's own core/options.h: tebvs's installed headers must not pick it
// up (they include "tebvs/core/options.h"), and this project must be able to
// include it as "core/options.h" next to <tebvs/tebvs.h>.
#ifndef CONSUMER_CORE_OPTIONS_H_
#define CONSUMER_CORE_OPTIONS_H_

namespace consumer {
struct Options {
  int cycles = 6;  // receding-horizon cycles per planner
};
}  // namespace consumer

#endif  // CONSUMER_CORE_OPTIONS_H_
