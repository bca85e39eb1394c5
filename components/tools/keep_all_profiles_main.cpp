// keep_all_profiles: a copy of a Fast DDS profiles file in which the named data_reader profiles
// keep every sample (history KEEP_ALL, the given resource limits); everything else, QoS on the
// wire (reliability, durability, deadline) included, is copied unchanged. The recorder runs on
// such a copy: the shipped per-sample realtime readers keep the newest sample per vehicle, which
// a consumer wants and a recorder must not (docs/operations.md).
//   keep_all_profiles --profiles IN --out OUT --reader NAME [--reader NAME]...
//                     [--max-samples N] [--max-samples-per-instance N]
// Exit codes: 0 written, 2 bad flag, unreadable or malformed file (file:line), a named profile
// missing or defined twice, 1 the copy cannot be written.
#include <tinyxml2.h>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace {

using tinyxml2::XMLElement;

// The child `name` of `parent`, created (at the end) when it is missing.
XMLElement* child(XMLElement* parent, const char* name) {
  XMLElement* element = parent->FirstChildElement(name);
  return element != nullptr ? element : parent->InsertNewChildElement(name);
}

void set_text(XMLElement* parent, const char* name, const std::string& text) {
  child(parent, name)->SetText(text.c_str());
}

// Every data_reader profile element below `element`, by profile name.
void collect_readers(XMLElement* element, std::multimap<std::string, XMLElement*>& readers) {
  for (XMLElement* e = element->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == "data_reader") {
      const char* name = e->Attribute("profile_name");
      if (name != nullptr) readers.emplace(name, e);
    }
    collect_readers(e, readers);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "LeanGuard keep_all_profiles: a profiles copy whose named readers keep every sample"};
  std::string in_path, out_path;
  std::vector<std::string> names;
  std::uint64_t max_samples = 102400000, max_samples_per_instance = 100000;
  app.add_option("--profiles", in_path, "Fast DDS profiles file to copy")->required();
  app.add_option("--out", out_path, "the copy")->required();
  app.add_option("--reader", names, "data_reader profile_name to make KEEP_ALL (repeatable)")
      ->required();
  app.add_option("--max-samples", max_samples, "resourceLimitsQos max_samples of those readers")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--max-samples-per-instance", max_samples_per_instance,
                 "resourceLimitsQos max_samples_per_instance of those readers")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  tinyxml2::XMLDocument document;
  if (document.LoadFile(in_path.c_str()) != tinyxml2::XML_SUCCESS) {
    std::cerr << in_path << ":" << document.ErrorLineNum() << ": " << document.ErrorStr() << '\n';
    return 2;
  }
  if (document.RootElement() == nullptr) {
    std::cerr << in_path << ": no root element\n";
    return 2;
  }
  std::multimap<std::string, XMLElement*> readers;
  collect_readers(document.RootElement(), readers);
  for (const std::string& name : names) {
    const auto count = readers.count(name);
    if (count != 1) {
      std::cerr << in_path << ": --reader " << name << ": "
                << (count == 0 ? "no data_reader profile of that name"
                               : "data_reader profile defined " + std::to_string(count) + " times")
                << '\n';
      return 2;
    }
    XMLElement* topic = child(readers.find(name)->second, "topic");
    set_text(child(topic, "historyQos"), "kind", "KEEP_ALL");
    XMLElement* limits = child(topic, "resourceLimitsQos");
    set_text(limits, "max_samples", std::to_string(max_samples));
    set_text(limits, "max_samples_per_instance", std::to_string(max_samples_per_instance));
  }
  if (document.SaveFile(out_path.c_str()) != tinyxml2::XML_SUCCESS) {
    std::cerr << "keep_all_profiles: " << out_path << ": cannot write\n";
    return 1;
  }
  return 0;
}
