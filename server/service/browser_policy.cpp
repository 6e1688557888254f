#include "service/browser_policy.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>

#include <openssl/evp.h>

#include "core/content_hash.h"

namespace lucent {
namespace {

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// "Host: name:port" -> "name"; "[::1]:8080" -> "[::1]".
std::string hostName(const std::string& authority) {
  if (!authority.empty() && authority.front() == '[') return authority.substr(0, authority.find(']') + 1);
  return authority.substr(0, authority.find(':'));
}

bool isIpLiteral(const std::string& host) {
  unsigned char address[16];
  if (host.size() > 2 && host.front() == '[' && host.back() == ']')
    return inet_pton(AF_INET6, host.substr(1, host.size() - 2).c_str(), address) == 1;
  return inet_pton(AF_INET, host.c_str(), address) == 1;
}

bool hostAllowed(const std::string& host, const BrowserPolicy& policy) {
  if (isIpLiteral(host) || host == "localhost" || (host.size() > 10 && host.ends_with(".localhost"))) return true;
  return std::any_of(policy.allowedHosts.begin(), policy.allowedHosts.end(),
                     [&](const std::string& allowed) { return allowed == "*" || lowercase(allowed) == host; });
}

std::string base64(const std::string& bytes) {
  std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()), reinterpret_cast<const unsigned char*>(bytes.data()),
                                static_cast<int>(bytes.size()));
  out.resize(static_cast<size_t>(n));
  return out;
}

}  // namespace

std::optional<HttpProblem> refusedByBrowserPolicy(const httplib::Request& req, const BrowserPolicy& policy) {
  const std::string authority = lowercase(req.get_header_value("Host"));
  const std::string host = hostName(authority);
  if (!hostAllowed(host, policy))
    return problem(421, "the Host '" + host + "' is not a name this service answers to (lucent serve --allowed-host adds one)");
  if (req.method == "GET" || req.method == "HEAD") return std::nullopt;
  if (req.has_header("Origin")) {
    const std::string origin = lowercase(req.get_header_value("Origin"));
    const size_t scheme = origin.find("://");
    if (scheme == std::string::npos || origin.substr(scheme + 3) != authority)
      return problem(403, "a cross-origin " + req.method + " from '" + origin + "' is refused: only the service's own page may send one");
  } else if (lowercase(req.get_header_value("Sec-Fetch-Site")) == "cross-site") {
    return problem(403, "a cross-site " + req.method + " is refused: only the service's own page may send one");
  }
  return std::nullopt;
}

void addResponseHeaders(httplib::Response& res) {
  res.set_header("X-Content-Type-Options", "nosniff");
  res.set_header("Cache-Control", "no-store");
}

std::string pageSecurityPolicy(std::string_view page) {
  const size_t open = page.find("<script>"), close = page.find("</script>");
  std::string scripts = "'none'";
  if (open != std::string_view::npos && close != std::string_view::npos) {
    const std::string_view script = page.substr(open + 8, close - open - 8);
    Sha256 sha;
    sha.update(script.data(), script.size());
    scripts = "'sha256-" + base64(sha.digest()) + "'";
  }
  return "default-src 'none'; script-src " + scripts +
         "; style-src 'unsafe-inline'; img-src 'self' blob: data:; connect-src 'self'; base-uri 'none'; form-action 'none'; "
         "frame-ancestors 'none'";
}

}  // namespace lucent
