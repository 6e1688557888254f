// BrowserPolicy on its own: which Host names a request may be sent to (DNS rebinding), which
// POSTs a browser may make (cross-site requests), with ports, IPv6 literals and case.
#include <gtest/gtest.h>

#include "service/browser_policy.h"

namespace lucent {
namespace {

httplib::Request request(const std::string& method, const std::string& host, const httplib::Headers& more = {}) {
  httplib::Request r;
  r.method = method;
  r.headers = more;
  r.headers.emplace("Host", host);
  return r;
}

int status(const httplib::Request& r, const BrowserPolicy& policy = {}) {
  const std::optional<HttpProblem> p = refusedByBrowserPolicy(r, policy);
  return p ? p->status : 200;
}

TEST(BrowserPolicy, IpLiteralsAndLocalhostAreServedAndOtherNamesOnlyWhenAllowed) {
  for (const char* host : {"127.0.0.1:8080", "127.0.0.1", "[::1]:8080", "[::1]", "LOCALHOST:8080", "app.localhost", "10.1.2.3:80"})
    EXPECT_EQ(status(request("GET", host)), 200) << host;
  for (const char* host : {"attacker.example:8080", "localhost.attacker.example", "[not-an-address]:80", "", "127.0.0.1.nip.io"})
    EXPECT_EQ(status(request("GET", host)), 421) << host;
  EXPECT_EQ(status(request("GET", "Lucent.Internal:80"), {{"lucent.internal"}}), 200);
  EXPECT_EQ(status(request("GET", "anything.example"), {{"*"}}), 200);
}

TEST(BrowserPolicy, APostFromAnotherOriginIsRefusedAndOneFromTheServiceItselfIsNot) {
  EXPECT_EQ(status(request("POST", "127.0.0.1:8080", {{"Origin", "http://127.0.0.1:8080"}})), 200);
  EXPECT_EQ(status(request("POST", "[::1]:8080", {{"Origin", "http://[::1]:8080"}})), 200);
  EXPECT_EQ(status(request("POST", "127.0.0.1:8080", {{"Origin", "http://127.0.0.1:9090"}})), 403) << "another port is another origin";
  EXPECT_EQ(status(request("POST", "127.0.0.1:8080", {{"Origin", "https://attacker.example"}})), 403);
  EXPECT_EQ(status(request("POST", "127.0.0.1:8080", {{"Origin", "null"}})), 403);
  EXPECT_EQ(status(request("POST", "127.0.0.1:8080", {{"Sec-Fetch-Site", "cross-site"}})), 403);
  EXPECT_EQ(status(request("POST", "127.0.0.1:8080", {{"Sec-Fetch-Site", "same-origin"}})), 200);
  EXPECT_EQ(status(request("POST", "127.0.0.1:8080")), 200) << "a client that is not a browser sends neither";
  EXPECT_EQ(status(request("GET", "127.0.0.1:8080", {{"Origin", "https://attacker.example"}})), 200) << "a GET changes nothing";
}

TEST(BrowserPolicy, ThePagesPolicyAllowsItsOneScriptByHashAndNoFraming) {
  const std::string policy = pageSecurityPolicy("<p>x</p><script>run();</script>");
  EXPECT_NE(policy.find("script-src 'sha256-"), std::string::npos) << policy;
  EXPECT_NE(policy.find("frame-ancestors 'none'"), std::string::npos) << policy;
  EXPECT_NE(pageSecurityPolicy("<script>run(2);</script>"), policy) << "the hash is of the script";
  EXPECT_NE(pageSecurityPolicy("no script").find("script-src 'none'"), std::string::npos);
}

}  // namespace
}  // namespace lucent
