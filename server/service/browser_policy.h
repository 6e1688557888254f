#pragma once
// BrowserPolicy: what `lucent serve` refuses and says to browsers, since a developer's local
// service is reachable from every page the developer opens.
// - DNS rebinding: a page on a name the attacker controls re-points that name at 127.0.0.1 and
//   reads the answers as its own origin. A request whose Host is not an allowed name is refused
//   (421): IP literals and localhost always, other names only as --allowed-host lists them.
// - Cross-site requests: a page may POST a multipart body anywhere without asking (a "simple"
//   request), so any page could send a hostile model to 127.0.0.1:8080. A POST whose Origin is
//   not the Host it is sent to, or that the browser marks Sec-Fetch-Site: cross-site, is refused
//   (403). Clients that are not browsers send neither header and are not affected.
// - Every response says nosniff and no-store; the page forbids framing and any script but its own.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <httplib.h>

#include "service/problem.h"

namespace lucent {

struct BrowserPolicy {
  std::vector<std::string> allowedHosts;  // names besides IP literals and localhost; "*": any
};

// The problem to answer instead of routing `req`, or nothing when it may proceed.
std::optional<HttpProblem> refusedByBrowserPolicy(const httplib::Request& req, const BrowserPolicy& policy);

// The headers every response carries.
void addResponseHeaders(httplib::Response& res);

// The preview page's Content-Security-Policy: its one inline script by its SHA-256, its inline
// styles, images from blob: URLs, requests to itself, no framing.
std::string pageSecurityPolicy(std::string_view page);

}  // namespace lucent
