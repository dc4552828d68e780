// libFuzzer harness: the MJCF exporter. Every model the loader accepts must export, with and
// without the fluid model, as XML that libxml2 reads as well-formed; anything else aborts.
#include <libxml/parser.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_common.hpp"
#include "uvms/io/mjcf_export.hpp"
#include "uvms/io/model_io.hpp"

namespace {

void require_well_formed(const std::string& xml) {
  xmlDocPtr doc =
      xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "export.xml", nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_HUGE);
  if (doc == nullptr) {
    std::fprintf(stderr, "to_mjcf wrote XML that is not well-formed:\n%s\n", xml.c_str());
    std::abort();
  }
  xmlFreeDoc(doc);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uvms::fuzz::accept_input_errors([&] {
    const uvms::Model model = uvms::parse_model(uvms::fuzz::text_of(data, size), "fuzz");
    for (const bool fluid : {false, true}) {
      uvms::MjcfOptions options;
      options.fluid = fluid;
      require_well_formed(uvms::to_mjcf(model, options));
    }
  });
  return 0;
}
