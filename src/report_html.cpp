#include "report_html.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace quad_domains_tool {

const std::string& three_js();         // cmake/embed_three_js.cmake
const std::string& three_js_license(); // the same
const char* three_js_version();

namespace {

// JSON text that is safe inside a <script> element: no "</" sequence.
std::string json_string(const std::string& s)
{
  std::ostringstream os;
  os << '"';
  for(char c : s) {
    switch(c) {
    case '"': os << "\\\""; break;
    case '\\': os << "\\\\"; break;
    case '\n': os << "\\n"; break;
    case '<': os << "\\u003c"; break;
    case '>': os << "\\u003e"; break;
    case '&': os << "\\u0026"; break;
    default:
      if(static_cast<unsigned char>(c) < 0x20) os << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
      else os << c;
    }
  }
  os << '"';
  return os.str();
}

std::string html(const std::string& s)
{
  std::string out;
  for(char c : s) {
    if(c == '<') out += "&lt;";
    else if(c == '>') out += "&gt;";
    else if(c == '&') out += "&amp;";
    else if(c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

template <class T>
void json_array(std::ostream& os, const std::vector<T>& v)
{
  os << '[';
  for(std::size_t i = 0; i < v.size(); ++i) os << (i ? "," : "") << v[i];
  os << ']';
}

template <class T>
void json_array(std::ostream& os, const std::vector<std::vector<T>>& v)
{
  os << '[';
  for(std::size_t i = 0; i < v.size(); ++i) {
    os << (i ? "," : "");
    json_array(os, v[i]);
  }
  os << ']';
}

// A JSON object of named arrays.
template <class... Arrays>
void json_object(std::ostream& os, const std::pair<const char*, const Arrays&>&... fields)
{
  const char* separator = "{";
  ((os << separator << '"' << fields.first << "\":", json_array(os, fields.second), separator = ","), ...);
  os << '}';
}

void json_mesh(std::ostream& os, const Report_mesh& m)
{
  json_object(os, std::pair<const char*, const std::vector<double>&>("points", m.points),
              std::pair<const char*, const std::vector<std::uint32_t>&>("quads", m.quads),
              std::pair<const char*, const std::vector<std::uint32_t>&>("groups", m.groups));
}

// The page's own code: views, a shared orbiting camera, the domain drawing, and a check of what
// was drawn (the browser test reads it from the body's data attributes).
const char* const page_script = R"JS(
"use strict";
const status = { views: 0, drawn: [], errors: [] };
window.addEventListener("error", (e) => { status.errors.push(String(e.message)); publish(); });
const console_error = console.error.bind(console); // three.js reports WebGL failures there
console.error = (...args) => { status.errors.push(args.map(String).join(" ")); console_error(...args); };
function publish() {
  document.body.dataset.views = String(status.views);
  document.body.dataset.drawn = status.drawn.join(",");
  document.body.dataset.errors = String(status.errors.length);
  document.getElementById("status").textContent = status.errors.length ? "errors: " + status.errors.join("; ") : "";
}
const data = JSON.parse(document.getElementById("report-data").textContent);

function colour(i) { // spread around the hue circle, as the tool's patches.ply
  const h = ((i * 0.618033988749895) % 1) * 6, s = 0.55, v = 0.95, k = Math.floor(h), f = h - k;
  const a = v * (1 - s), b = v * (1 - s * f), c = v * (1 - s * (1 - f));
  return [[v, c, a], [b, v, a], [a, v, c], [a, b, v], [c, a, v], [v, a, b]][k % 6];
}

function surface(m, coloured) { // quads split in two, one colour per quad, flat shaded
  const n = m.quads.length / 4, pos = new Float32Array(n * 18), col = new Float32Array(n * 18);
  for (let q = 0; q < n; ++q) {
    const c = coloured ? colour(m.groups[q]) : [0.82, 0.82, 0.8];
    [0, 1, 2, 0, 2, 3].forEach((corner, j) => {
      const v = m.quads[4 * q + corner];
      for (let x = 0; x < 3; ++x) { pos[18 * q + 3 * j + x] = m.points[3 * v + x]; col[18 * q + 3 * j + x] = c[x]; }
    });
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
  g.setAttribute("color", new THREE.BufferAttribute(col, 3));
  g.computeVertexNormals();
  const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
  return new THREE.Mesh(g, material);
}

function lines(points, segments, rgb) {
  const g = new THREE.BufferGeometry();
  const pos = new Float32Array(segments.length * 3);
  segments.forEach((v, i) => { for (let x = 0; x < 3; ++x) pos[3 * i + x] = points[3 * v + x]; });
  g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: new THREE.Color(rgb[0], rgb[1], rgb[2]) }));
}
function chain_segments(chains) {
  const s = [];
  for (const c of chains) for (let i = 0; i + 1 < c.length; ++i) s.push(c[i], c[i + 1]);
  return s;
}
function quad_edges(m) {
  const s = [];
  for (let q = 0; q < m.quads.length; q += 4) for (let j = 0; j < 4; ++j) s.push(m.quads[q + j], m.quads[q + (j + 1) % 4]);
  return s;
}

const scenes = [new THREE.Scene(), new THREE.Scene(), new THREE.Scene()];
const titles = ["Input: " + data.before_count + " separatrices", "Simplified: " + data.patches + " patches",
                data.remesh.quads.length ? "Remesh: " + data.remesh.quads.length / 4 + " quads" : "No remesh"];
scenes[0].add(surface(data.input, false), lines(data.input.points, chain_segments(data.before), [0.8, 0.1, 0.1]));
scenes[1].add(surface(data.input, true), lines(data.input.points, chain_segments(data.after), [0.05, 0.05, 0.05]));
if (data.remesh.quads.length)
  scenes[2].add(surface(data.remesh, true), lines(data.remesh.points, quad_edges(data.remesh), [0.15, 0.15, 0.15]));

// One camera for the three views, orbiting the input's bounding box.
const box = new THREE.Box3().setFromBufferAttribute(new THREE.BufferAttribute(new Float32Array(data.input.points), 3));
const centre = box.getCenter(new THREE.Vector3()), radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-9);
const camera = new THREE.PerspectiveCamera(35, 1, radius / 100, radius * 100);
const light = new THREE.DirectionalLight(0xffffff, 2.2);
camera.add(light);
for (const s of scenes) { s.background = new THREE.Color(1, 1, 1); s.add(new THREE.AmbientLight(0xffffff, 0.9)); }
let theta = 0.6, phi = 1.1, zoom = 1, distance = radius * 3;
function place() { // the bounding sphere just fits the narrower field of view, times the zoom
  const half = Math.min(camera.fov * Math.PI / 360, Math.atan(Math.tan(camera.fov * Math.PI / 360) * camera.aspect));
  distance = zoom * 1.05 * radius / Math.sin(half);
  camera.position.set(centre.x + distance * Math.sin(phi) * Math.cos(theta), centre.y + distance * Math.cos(phi),
                      centre.z + distance * Math.sin(phi) * Math.sin(theta));
  camera.lookAt(centre);
}

const canvas = document.getElementById("views");
const renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
function render() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  renderer.setSize(w, h, false);
  const third = Math.floor(w / 3);
  camera.aspect = third / h;
  camera.updateProjectionMatrix();
  place();
  renderer.setScissorTest(true);
  for (let i = 0; i < 3; ++i) {
    renderer.setViewport(i * third, 0, third, h);
    renderer.setScissor(i * third, 0, third, h);
    scenes[i].add(camera);
    renderer.render(scenes[i], camera);
  }
}
let dragging = null;
canvas.addEventListener("pointerdown", (e) => { dragging = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
canvas.addEventListener("pointerup", () => { dragging = null; });
canvas.addEventListener("pointermove", (e) => {
  if (!dragging) return;
  theta += (e.clientX - dragging[0]) * 0.01;
  phi = Math.min(Math.PI - 0.01, Math.max(0.01, phi - (e.clientY - dragging[1]) * 0.01));
  dragging = [e.clientX, e.clientY];
  render();
});
canvas.addEventListener("wheel", (e) => { e.preventDefault(); zoom *= Math.exp(e.deltaY * 0.001); render(); }, { passive: false });
window.addEventListener("resize", render);

// What each view drew: its pixels that are not the white background.
function check() {
  const gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight, third = Math.floor(w / 3);
  const pixels = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  status.views = 3;
  status.drawn = [0, 0, 0];
  for (let y = 0; y < h; ++y)
    for (let x = 0; x < 3 * third; ++x) {
      const p = 4 * (y * w + x);
      if (pixels[p] < 250 || pixels[p + 1] < 250 || pixels[p + 2] < 250) status.drawn[Math.floor(x / third)]++;
    }
  publish();
}

// The domain: its rectangles on shelves, each with its index and integer size; a rectangle whose
// opposite sides differ on the surface by more than half again is outlined in red, with the ratio.
function domain_drawing() {
  const svg = document.getElementById("domain"), rects = data.rectangles;
  if (!rects.length) return;
  const order = rects.map((r, i) => i).sort((a, b) => rects[b][1] - rects[a][1]);
  const gap = 1, width = Math.max(...rects.map((r) => r[0])) * 4 + gap;
  let x = 0, y = 0, shelf = 0, parts = [];
  const total = Math.max(width, Math.sqrt(rects.reduce((s, r) => s + (r[0] + gap) * (r[1] + gap), 0)) * 1.6);
  for (const i of order) {
    const [w, h] = rects[i];
    if (x + w > total) { x = 0; y += shelf + gap; shelf = 0; }
    const c = colour(i).map((v) => Math.round(255 * v));
    // The label along the rectangle's longer side, as large as fits.
    const strained = data.strain[i] > 1.5;
    const label = `${i}: ${w}\u00d7${h}` + (strained ? ` (${data.strain[i].toFixed(1)})` : ""), tall = h > w,
          long = Math.max(w, h), short = Math.min(w, h);
    const size = Math.min(long / (0.62 * label.length), 0.8 * short), cx = x + w / 2, cy = y + h / 2;
    parts.push(`<rect x="${x}" y="${y}" width="${w}" height="${h}" fill="rgb(${c})" stroke="${strained ? "#d00" : "#333"}" stroke-width="${total / (strained ? 250 : 600)}"/>` +
               `<text x="${cx}" y="${cy}" font-size="${size}" text-anchor="middle" dominant-baseline="central"` +
               (tall ? ` transform="rotate(-90 ${cx} ${cy})"` : "") + `>${label}</text>`);
    x += w + gap;
    shelf = Math.max(shelf, h);
  }
  svg.setAttribute("viewBox", `0 0 ${total} ${y + shelf}`);
  svg.innerHTML = parts.join("");
}

document.querySelectorAll(".view-title").forEach((e, i) => { e.textContent = titles[i]; });
domain_drawing();
render();
check();
)JS";

const char* const page_style = R"CSS(
body { font-family: sans-serif; margin: 1em; color: #222; }
h1 { font-size: 1.3em; margin: 0 0 0.5em 0; }
h2 { font-size: 1.1em; margin: 1em 0 0.4em 0; }
#views { width: 100%; height: min(62vh, 36vw); display: block; border: 1px solid #ccc; touch-action: none; }
.titles { display: flex; } .view-title { flex: 1; text-align: center; font-weight: bold; padding: 0.3em; }
#domain { width: 100%; max-height: 60vh; border: 1px solid #ccc; }
table { border-collapse: collapse; } td { padding: 0.15em 0.8em; border-bottom: 1px solid #eee; }
td:first-child { color: #555; } #status { color: #b00; }
.note { color: #666; font-size: 0.85em; }
)CSS";

} // namespace

void write_report_html(std::ostream& os, const Report_data& d)
{
  std::size_t patches = 0;
  for(std::uint32_t g : d.input.groups) patches = (std::max)(patches, std::size_t(g) + 1);
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>Quad_domains: "
     << html(d.title) << "</title>\n<style>" << page_style << "</style>\n</head><body>\n"
     << "<h1>" << html(d.title) << "</h1>\n"
     << "<div class=\"titles\"><div class=\"view-title\"></div><div class=\"view-title\"></div><div class=\"view-title\"></div></div>\n"
     << "<canvas id=\"views\"></canvas>\n<p class=\"note\">Drag to turn the three views together, scroll to zoom.</p>\n"
     << "<p id=\"status\"></p>\n<h2>Summary</h2>\n<table>\n";
  for(const auto& row : d.summary) os << "<tr><td>" << html(row.first) << "</td><td>" << html(row.second) << "</td></tr>\n";
  os << "</table>\n<h2>Domain: " << d.rectangles.size()
     << " rectangles (width \u00d7 height in quads; outlined in red, with the ratio: opposite sides more than 1.5 times "
        "apart on the surface)</h2>\n"
     << "<svg id=\"domain\" xmlns=\"http://www.w3.org/2000/svg\"></svg>\n"
     << "<p class=\"note\">Drawn with three.js " << three_js_version() << " (MIT license, below), inlined.</p>\n";
  std::vector<std::vector<std::size_t>> rectangles;
  for(const auto& r : d.rectangles) rectangles.push_back({r[0], r[1]});
  os << "<script type=\"application/json\" id=\"report-data\">{\"input\":";
  json_mesh(os, d.input);
  os << ",\"remesh\":";
  json_mesh(os, d.remesh);
  for(const auto& [name, chains] : {std::make_pair("before", &d.before), std::make_pair("after", &d.after)}) {
    os << ",\"" << name << "\":";
    json_array(os, *chains);
  }
  os << ",\"rectangles\":";
  json_array(os, rectangles);
  os << ",\"strain\":";
  json_array(os, d.strain);
  os << ",\"before_count\":" << d.before.size() << ",\"patches\":" << patches << ",\"title\":" << json_string(d.title)
     << "}</script>\n";
  // three.js as CommonJS, given an `exports` object of its own.
  os << "<script>\n/*\n" << three_js_license() << "*/\nvar THREE = (function () { var exports = {};\n" << three_js()
     << "\nreturn exports; })();\n</script>\n<script>" << page_script << "</script>\n</body></html>\n";
}

} // namespace quad_domains_tool
