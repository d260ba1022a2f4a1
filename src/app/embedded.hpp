#pragma once
// The default scenario (scenarios/traffic_jam.yaml) and its net, compiled into the binary so
// `pfdrive run` works from any folder.
#include <string>

namespace pfdrive::app {

struct EmbeddedScenario {
  std::string scenario_name;  // file name, e.g. "traffic_jam.yaml"
  std::string net_name;       // file name of the net it names, e.g. "circuit2.net.xml"
  std::string scenario_yaml;
  std::string net_xml;
};

const EmbeddedScenario& embeddedDefault();

}  // namespace pfdrive::app
