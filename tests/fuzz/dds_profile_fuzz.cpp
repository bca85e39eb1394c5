// The DDS profile policy (components/common/dds/profile_policy.hpp) on any XML profiles file,
// taken as Participant does: tinyxml2 first (a refusal naming the line), then Fast DDS's own
// parser, then every participant profile the file declares through check_participant_qos()
// under both scopes. Fast DDS's profile store is emptied after each input.
#include <tinyxml2.h>

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>

#include <string>
#include <vector>

#include "components/common/dds/profile_policy.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

void collect_participant_profiles(const tinyxml2::XMLElement* element,
                                  std::vector<std::string>& names) {
  for (; element != nullptr; element = element->NextSiblingElement()) {
    if (std::string(element->Name()) == "participant") {
      if (const char* name = element->Attribute("profile_name")) names.emplace_back(name);
    }
    collect_participant_profiles(element->FirstChildElement(), names);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Fast DDS reports every rejected file on stdout; the verdict is its return code.
  eprosima::fastdds::dds::Log::ClearConsumers();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace dds = eprosima::fastdds::dds;
  const char* text = reinterpret_cast<const char*>(data);
  tinyxml2::XMLDocument document;
  if (document.Parse(text, size) != tinyxml2::XML_SUCCESS) return 0;
  std::vector<std::string> names;
  collect_participant_profiles(document.RootElement(), names);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_string(text, size) ==
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    for (const std::string& name : names) {
      dds::DomainParticipantQos qos;
      if (factory->get_participant_qos_from_profile(name, qos) !=
          eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        continue;
      leanguard::dds::check_participant_qos(qos, leanguard::dds::required_scope(name));
      leanguard::dds::check_participant_qos(qos, leanguard::dds::NetworkScope::kLoopbackOnly);
      leanguard::dds::check_participant_qos(qos, leanguard::dds::NetworkScope::kAny);
    }
  }
  eprosima::fastrtps::xmlparser::XMLProfileManager::DeleteInstance();
  return 0;
}
