#include "urdf_parse.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <fmt/format.h>

namespace poecal::detail {

namespace {

/// Collects urdfdom's console_bridge messages while it parses, so that a
/// failed parse says why in the InputError instead of on stderr.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::useOutputHandler(previous_); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages_.push_back(text);
  }
  std::vector<std::string> messages() && { return std::move(messages_); }

 private:
  console_bridge::OutputHandler* previous_;
  std::vector<std::string> messages_;
};

/// Hides console_bridge's handler: with none, console_bridge formats nothing.
class SilencedLog {
 public:
  SilencedLog() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(nullptr); }
  ~SilencedLog() { console_bridge::useOutputHandler(previous_); }
  SilencedLog(const SilencedLog&) = delete;
  SilencedLog& operator=(const SilencedLog&) = delete;

 private:
  console_bridge::OutputHandler* previous_;
};

}  // namespace

ParsedUrdf parse_with_messages(const std::string& xml) {
  if (xml.find('%') == std::string::npos) {
    CapturedLog log;
    auto urdf = urdf::parseURDF(xml);
    return {std::move(urdf), std::move(log).messages()};
  }
  ParsedUrdf parsed;
  {
    const SilencedLog silence;
    parsed.urdf = urdf::parseURDF(xml);
  }
  std::string escaped;
  escaped.reserve(xml.size() + 16);
  for (const char c : xml) escaped.append(c == '%' ? 2 : 1, c);
  CapturedLog log;
  urdf::parseURDF(escaped);
  parsed.messages = std::move(log).messages();
  return parsed;
}

std::string messages_text(const std::vector<std::string>& messages) {
  return messages.empty() ? "not a valid URDF" : fmt::format("{}", fmt::join(messages, "; "));
}

}  // namespace poecal::detail
