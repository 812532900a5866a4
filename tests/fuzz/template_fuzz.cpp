// libFuzzer target for methods::readTemplate (template head JSON).
// Any input must give a result or throw likeness::Error; anything else (a crash, a sanitizer report,
// another exception, an allocation past -rss_limit_mb) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "methods/template_head.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return likeness::fuzz::readFile("template.json", data, size,
                                    [](const std::string& path) { (void)likeness::methods::readTemplate(path); });
}
