// Reads a JSON array of LaTeX display-math bodies on stdin; renders each with KaTeX
// (throwOnError, strict) and prints a JSON array of null (rendered) or the error message.
// Usage: node katex_check.js /path/to/node_modules/katex
const katex = require(process.argv[2]);
let input = "";
process.stdin.on("data", (d) => (input += d));
process.stdin.on("end", () => {
  const out = JSON.parse(input).map((tex) => {
    try {
      katex.renderToString(tex, { displayMode: true, throwOnError: true, strict: "error" });
      return null;
    } catch (e) {
      return String(e.message || e);
    }
  });
  process.stdout.write(JSON.stringify(out));
});
