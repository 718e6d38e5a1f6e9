// What the site's widget manager uses in place of the sanitize-html package (with postcss,
// htmlparser2 and their dependencies, ~200 KB of the bundle): @jupyter-widgets/base-manager
// calls it as `sanitize(html, { allowedTags, allowedAttributes })` for a control's HTML
// description (description_allow_html). The same rules as sanitize-html's defaults with those
// options: a tag not allowed is dropped and its text kept (the text of script, style, textarea,
// option, noscript dropped too), comments dropped, an attribute kept only if allowed for the tag
// or for every tag ("aria-*": a prefix), a URL in href or src only with an allowed scheme (or
// none: a relative URL). The HTML is parsed in an inert document (DOMParser: nothing runs, no
// image loads).
const DROP_CONTENT = new Set(["script", "style", "textarea", "option", "noscript"]);
const SCHEME = /^\s*([a-z][a-z0-9+.-]*):/i;
const SCHEMES = new Set(["http", "https", "ftp", "mailto", "tel"]);

export default function sanitize(html, { allowedTags = [], allowedAttributes = {} } = {}) {
  const tags = new Set(allowedTags);
  const attributeAllowed = (tag, name) => [...(allowedAttributes[tag] || []), ...(allowedAttributes["*"] || [])]
    .some((p) => (p.endsWith("*") ? name.startsWith(p.slice(0, -1)) : p === name));
  const body = new DOMParser().parseFromString("<!doctype html><body>" + html, "text/html").body;
  (function clean(node) {
    for (const child of Array.from(node.childNodes)) {
      if (child.nodeType === Node.TEXT_NODE) continue;
      if (child.nodeType !== Node.ELEMENT_NODE) { child.remove(); continue; }
      const tag = child.localName;
      if (DROP_CONTENT.has(tag) && !tags.has(tag)) { child.remove(); continue; }
      clean(child);
      if (!tags.has(tag)) { child.replaceWith(...child.childNodes); continue; }
      for (const { name, value } of Array.from(child.attributes)) {
        const scheme = (name === "href" || name === "src") && SCHEME.exec(value);
        if (!attributeAllowed(tag, name) || (scheme && !SCHEMES.has(scheme[1].toLowerCase()))) {
          child.removeAttribute(name);
        }
      }
    }
  })(body);
  return body.innerHTML;
}
