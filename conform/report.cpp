#include "conform/report.h"

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "core/diagnostics.h"

namespace bumpview::conform {

namespace {

std::string escape(std::string_view text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default:
                // XML 1.0 forbids most control characters even as references.
                if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r')
                    out += '?';
                else
                    out += c;
        }
    }
    return out;
}

std::string fixed(double value, int decimals) {
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string statusClass(const WorldResult& result) {
    switch (result.status) {
        case Status::Pass: return "pass";
        case Status::Fail: return "fail";
        case Status::Error: return "error";
        case Status::NoReference: return "noref";
    }
    return "error";
}

std::string imageCell(const std::string& file, const std::string& alt) {
    if (file.empty()) return "<td class=\"img\"><span class=\"none\">" + escape(alt) + "</span></td>";
    const std::string href = std::string(kReportImageFolder) + "/" + file;
    return "<td class=\"img\"><a href=\"" + escape(href) + "\"><img src=\"" + escape(href) + "\" alt=\"" +
           escape(alt) + "\"></a></td>";
}

constexpr const char* kStyle = R"(body{font:14px/1.4 sans-serif;margin:1em;background:#fafafa;color:#222}
h1{font-size:20px;margin:0 0 .4em}
.summary span{display:inline-block;margin-right:1.2em;padding:.2em .6em;border-radius:4px;background:#eee}
.summary .pass{background:#cfeccf}.summary .fail{background:#f6caca}.summary .error{background:#f3d9a6}.summary .noref{background:#dde}
.filters{margin:.8em 0}
table{border-collapse:collapse;width:100%}
th,td{border:1px solid #ccc;padding:4px;vertical-align:top;text-align:left}
th{background:#eee}
td.img img{width:200px;height:auto;display:block;background:#000}
td.img .none{display:inline-block;width:200px;color:#888}
tr.pass td.status{background:#cfeccf}tr.fail td.status{background:#f6caca}
tr.error td.status{background:#f3d9a6}tr.noref td.status{background:#dde}
tr.hidden{display:none}
pre{white-space:pre-wrap;margin:0;font-size:12px;max-width:40em;max-height:12em;overflow:auto}
.expected{color:#555;font-style:italic})";

// Filters come from the two controls and from the URL hash ("#failed", "#method=normal",
// "#failed&method=normal"), so a page can be opened already filtered.
constexpr const char* kScript = R"(function applyFilters(){
  var failedOnly=document.getElementById('failedOnly').checked;
  var method=document.getElementById('method').value;
  var rows=document.querySelectorAll('tr.result'),shown=0;
  for(var i=0;i<rows.length;i++){
    var r=rows[i];
    var hide=(failedOnly&&r.dataset.status!=='fail'&&r.dataset.status!=='error')||(method!==''&&r.dataset.method!==method);
    r.classList.toggle('hidden',hide);
    if(!hide)shown++;
  }
  document.getElementById('shown').textContent=shown+' of '+rows.length+' rows shown';
}
function readHash(){
  var parts=location.hash.replace(/^#/,'').split('&');
  var failedOnly=false,method='';
  for(var i=0;i<parts.length;i++){
    if(parts[i]==='failed')failedOnly=true;
    else if(parts[i].indexOf('method=')===0)method=decodeURIComponent(parts[i].substring(7));
  }
  document.getElementById('failedOnly').checked=failedOnly;
  var select=document.getElementById('method');
  for(var j=0;j<select.options.length;j++)if(select.options[j].value===method)select.value=method;
  applyFilters();
}
function writeHash(){
  var parts=[];
  if(document.getElementById('failedOnly').checked)parts.push('failed');
  var method=document.getElementById('method').value;
  if(method!=='')parts.push('method='+encodeURIComponent(method));
  history.replaceState(null,'',parts.length?'#'+parts.join('&'):location.pathname);
  applyFilters();
}
// Says whether every image file was found: a report moved without its images folder shows it.
window.addEventListener('load',function(){
  var images=document.querySelectorAll('td.img img'),loaded=0;
  for(var i=0;i<images.length;i++)if(images[i].complete&&images[i].naturalWidth>0)loaded++;
  document.getElementById('images').textContent=loaded+' of '+images.length+' images loaded';
});
window.addEventListener('hashchange',readHash);
document.addEventListener('DOMContentLoaded',function(){
  document.getElementById('failedOnly').addEventListener('change',writeHash);
  document.getElementById('method').addEventListener('change',writeHash);
  readHash();
});)";

}  // namespace

bool writeHtmlReport(const RunSummary& summary, const std::filesystem::path& outDir, core::DiagnosticSink& sink) {
    std::error_code error;
    std::filesystem::create_directories(outDir, error);
    const std::filesystem::path file = outDir / "index.html";
    std::ofstream out(file, std::ios::binary);
    if (!out) {
        sink.error({}, "cannot write '" + file.string() + "'");
        return false;
    }
    std::set<std::string> methods;
    for (const WorldResult& result : summary.results) methods.insert(std::string(renderer::bumpMethodName(result.method)));

    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>bumpview conformance</title>\n"
        << "<style>" << kStyle << "</style>\n<script>" << kScript << "</script>\n</head><body>\n";
    out << "<h1>bumpview conformance</h1>\n<p class=\"summary\" id=\"summary\">"
        << "<span class=\"pass\">passed: " << summary.passed << "</span>"
        << "<span class=\"fail\">failed: " << summary.failed << "</span>"
        << "<span class=\"error\">errors: " << summary.errors << "</span>"
        << "<span class=\"noref\">no reference: " << summary.noReference << "</span>"
        << "<span>expected differences: " << summary.expectedDifferences << "</span>"
        << "<span>unexpected passes: " << summary.unexpectedPasses << "</span>"
        << "<span>" << summary.results.size() << " rows in " << fixed(summary.seconds, 1) << " s</span></p>\n";
    out << "<div class=\"filters\"><label><input type=\"checkbox\" id=\"failedOnly\"> failed and errors only</label> "
        << "<label>method <select id=\"method\"><option value=\"\">all</option>";
    for (const std::string& method : methods) out << "<option value=\"" << escape(method) << "\">" << escape(method) << "</option>";
    out << "</select></label> <span id=\"shown\"></span> <span id=\"images\"></span></div>\n";
    out << "<table>\n<thead><tr><th>world</th><th>method</th><th>status</th><th>reference</th><th>bumpview</th>"
           "<th>difference (Delta E)</th><th>metrics</th><th>times</th><th>diagnostics</th></tr></thead>\n<tbody>\n";
    for (const WorldResult& r : summary.results) {
        const std::string method(renderer::bumpMethodName(r.method));
        out << "<tr class=\"result " << statusClass(r) << "\" data-status=\"" << statusClass(r) << "\" data-method=\""
            << escape(method) << "\">";
        out << "<td>" << escape(r.world.relativePath) << "</td><td>" << escape(method) << "</td>";
        out << "<td class=\"status\"><b>" << escape(statusName(r.status)) << "</b>";
        if (!r.why.empty()) out << "<br>" << escape(r.why);
        if (r.expectedDifference())
            out << "<br><span class=\"expected\">expected difference: " << escape(r.expectation->reason) << "</span>";
        if (r.unexpectedPass())
            out << "<br><span class=\"expected\">listed as differing, but passes: " << escape(r.expectation->reason)
                << "</span>";
        out << "</td>";
        out << imageCell(r.referenceImage, "no reference") << imageCell(r.renderImage, "no render")
            << imageCell(r.diffImage, "no comparison");
        out << "<td>";
        if (r.metrics)
            out << "SSIM " << fixed(r.metrics->ssim, 4) << " (min " << fixed(r.thresholds.minSsim, 3) << ")<br>"
                << "share &Delta;E&gt;" << fixed(r.thresholds.deltaE, 1) << " (&plusmn;" << r.thresholds.positionTolerance
                << " px): " << fixed(r.metrics->shareAboveDeltaE, 4)
                << " (max " << fixed(r.thresholds.maxShare, 3) << ")<br>mean &Delta;E " << fixed(r.metrics->meanDeltaE, 2)
                << "<br>RMSE " << fixed(r.metrics->rmse, 4) << "<br>";
        out << r.width << "x" << r.height;
        if (!r.reference.empty()) out << "<br>reference: " << escape(r.referenceKind);
        if (r.backgroundFromReference) out << "<br>background: the reference's";
        out << "</td><td>load " << fixed(r.loadMilliseconds, 1) << " ms<br>prepare " << fixed(r.prepareMilliseconds, 1)
            << " ms<br>frame " << fixed(r.frameMilliseconds, 2) << " ms</td><td>";
        out << r.errorCount << " errors, " << r.warningCount << " warnings";
        if (!r.diagnostics.empty()) {
            out << "<pre>";
            for (const std::string& d : r.diagnostics) out << escape(d) << '\n';
            out << "</pre>";
        }
        out << "</td></tr>\n";
    }
    out << "</tbody></table>\n</body></html>\n";
    out.close();
    if (!out) {
        sink.error({}, "cannot write '" + file.string() + "'");
        return false;
    }
    return true;
}

bool writeJunitReport(const RunSummary& summary, const std::filesystem::path& file, core::DiagnosticSink& sink) {
    std::ofstream out(file, std::ios::binary);
    if (!out) {
        sink.error({}, "cannot write '" + file.string() + "'");
        return false;
    }
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << "<testsuites><testsuite name=\"bumpview conform\" tests=\"" << summary.results.size() << "\" failures=\""
        << summary.failed << "\" errors=\"" << summary.errors << "\" skipped=\"" << summary.noReference << "\" time=\""
        << fixed(summary.seconds, 3) << "\">\n";
    for (const WorldResult& r : summary.results) {
        const double seconds = (r.loadMilliseconds + r.prepareMilliseconds + r.frameMilliseconds) / 1000.0;
        out << "  <testcase classname=\"" << escape(r.world.relativePath) << "\" name=\""
            << escape(renderer::bumpMethodName(r.method)) << "\" time=\"" << fixed(seconds, 3) << "\">";
        std::string message = r.why;
        if (r.expectedDifference()) message += " (expected difference: " + r.expectation->reason + ")";
        switch (r.status) {
            case Status::Pass: break;
            case Status::Fail: out << "<failure message=\"" << escape(message) << "\"/>"; break;
            case Status::Error: out << "<error message=\"" << escape(message) << "\"/>"; break;
            case Status::NoReference: out << "<skipped message=\"" << escape(message) << "\"/>"; break;
        }
        std::ostringstream text;
        if (r.metrics)
            text << "ssim " << fixed(r.metrics->ssim, 4) << " share " << fixed(r.metrics->shareAboveDeltaE, 4)
                 << " reference " << r.reference.string() << '\n';
        text << "load_ms " << fixed(r.loadMilliseconds, 2) << " prepare_ms " << fixed(r.prepareMilliseconds, 2)
             << " frame_ms " << fixed(r.frameMilliseconds, 3) << '\n';
        for (const std::string& d : r.diagnostics) text << d << '\n';
        out << "<system-out>" << escape(text.str()) << "</system-out></testcase>\n";
    }
    out << "</testsuite></testsuites>\n";
    out.close();
    if (!out) {
        sink.error({}, "cannot write '" + file.string() + "'");
        return false;
    }
    return true;
}

}  // namespace bumpview::conform
