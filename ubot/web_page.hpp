#pragma once
// One self-contained HTML file: the Debian-packaged JavaScript libraries, our
// scripts and styles (ubot/data/web) and the data, all inlined, so the page
// opens from disk with no network.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ubot {

// Where the packaged libraries are looked for: $UBOT_JS_DIR, else
// /usr/share/javascript (Debian's libjs-* packages).
std::string javascriptDirectory();

// The text of a packaged library, e.g. "three/three.min.js"; InputError naming
// the file and the Debian package to install when it is missing.
std::string javascriptLibrary(const std::string& relative);

// A file of ubot/data/web (under dataDirectory()).
std::string webAsset(const std::string& name);

struct WebPage {
  std::string title;
  std::vector<std::string> libraries;  // javascriptLibrary paths, in load order
  std::vector<std::string> scripts;    // webAsset names, after the libraries
  std::vector<std::string> styles;     // webAsset names
  std::string body;                    // HTML inside <body>, before the scripts
  nlohmann::json data;                 // read by the scripts from <script id="ubot-data">
};

// The page's bytes: the same for the same inputs (no time, no paths).
std::string renderPage(const WebPage& p);

// Text made safe inside <script>: "</script" becomes "<\/script" (the same to JavaScript and JSON).
std::string scriptSafe(const std::string& text);
std::string htmlEscape(const std::string& text);

}  // namespace ubot
