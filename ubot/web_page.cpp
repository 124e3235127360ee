#include "web_page.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "module_description.hpp"
#include "search/input_error.hpp"

namespace ubot {

namespace {

std::string readWhole(const std::string& path, const std::string& hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open" + hint);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string packageOf(const std::string& relative) {
  if (relative.rfind("three/", 0) == 0) return "libjs-three";
  if (relative.rfind("chart.js/", 0) == 0) return "libjs-chart.js";
  return "the libjs package";
}

}  // namespace

std::string javascriptDirectory() {
  if (const char* env = std::getenv("UBOT_JS_DIR"); env && *env) return env;
  return "/usr/share/javascript";
}

std::string javascriptLibrary(const std::string& relative) {
  return readWhole(javascriptDirectory() + "/" + relative,
                   " (install the Debian package " + packageOf(relative) + ": tools/deps.sh)");
}

std::string webAsset(const std::string& name) { return readWhole(dataDirectory() + "/web/" + name, ""); }

std::string scriptSafe(const std::string& text) {
  // Only "</script" ends a script element; "<\/" means "</" in JavaScript strings, regular expressions and JSON.
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out.push_back(text[i]);
    if (text[i] == '<' && i + 7 < text.size() && text[i + 1] == '/' &&
        (text.compare(i + 2, 6, "script") == 0 || text.compare(i + 2, 6, "SCRIPT") == 0))
      out.push_back('\\');
  }
  return out;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

std::string renderPage(const WebPage& p) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     htmlEscape(p.title) + "</title>\n";
  for (const std::string& s : p.styles) html += "<style>\n" + webAsset(s) + "</style>\n";
  html += "</head>\n<body data-ready=\"false\" data-errors=\"\">\n";
  // Errors are recorded from the first script on, so a failing library shows too.
  html += "<script>\n" + scriptSafe(webAsset("errors.js")) + "</script>\n";
  html += p.body;
  html += "<script type=\"application/json\" id=\"ubot-data\">" + scriptSafe(p.data.dump()) + "</script>\n";
  for (const std::string& lib : p.libraries)
    html += "<script>/* " + lib + " */\n" + scriptSafe(javascriptLibrary(lib)) + "\n</script>\n";
  for (const std::string& s : p.scripts) html += "<script>\n" + scriptSafe(webAsset(s)) + "</script>\n";
  html += "</body>\n</html>\n";
  return html;
}

}  // namespace ubot
