// Scripted scenes and world-state streams for the tests, the demo and the benchmark: S14 (a
// person sits down, stands up, rests a hand on a box and on the table, picks up a tape), the
// Sally-Anne false-belief test, a head turning to a mug, a jittery still scene, and the 3-agent
// 20-object benchmark stream. Each is a scene file text and a JSON Lines stream text, so every
// consumer goes through the real readers.
#pragma once

#include <map>
#include <string>

namespace manava::situation {

struct Scenario {
  std::string name;
  std::string scene_yaml;
  std::string stream_jsonl;
  std::map<std::string, double> marks;  ///< phase times the tests refer to ("sit_start" …)
};

Scenario s14Scenario();
Scenario sallyAnneScenario();
Scenario attentionScenario();
/// The S14 scene held still for `seconds` with every pose jittered uniformly by ±amplitude per axis.
Scenario jitterScenario(double seconds, double amplitude, unsigned seed);
/// 3 humans and 20 objects: one walks round the table, one turns head and torso, one picks and
/// places objects; `hz` frames per second.
Scenario benchScenario(double seconds, double hz, unsigned seed);

}  // namespace manava::situation
