// Validates Kubernetes manifests offline against the Kubernetes API's JSON schemas, through the
// npm package kubernetes-models (each object is built as its model class and validate()d), and
// adds the two checks those schemas leave out: an unknown field is an error (the schemas allow
// any extra property; the API server drops it or, with strict field validation, refuses it), and
// a kustomization.yaml must list exactly the manifests beside it.
//
//   node validate.mjs --modules DIR [--expect-fail] PATH...
//
// DIR is the node_modules folder of an install of package.json (run.sh installs it outside the
// clone). PATH is a manifest, or a folder whose *.yaml files (not recursively) are checked.
// Exit 0 when every document is valid; 1 with one line per problem otherwise. --expect-fail
// turns it round for the broken test manifests: each file must hold at least one problem, and
// the line `# expect: TEXT` in it names text that one of its problems must contain.
import { readFileSync, readdirSync, statSync, existsSync } from "node:fs";
import { createRequire } from "node:module";
import { basename, dirname, join, resolve } from "node:path";

const args = process.argv.slice(2);
let modules = null;
let expectFail = false;
const paths = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === "--modules") modules = args[++i];
  else if (args[i] === "--expect-fail") expectFail = true;
  else paths.push(args[i]);
}
if (!modules || paths.length === 0) {
  console.error("usage: node validate.mjs --modules NODE_MODULES_DIR [--expect-fail] PATH...");
  process.exit(2);
}
// The packages live outside the clone: resolve them from there, not from this file.
const require = createRequire(join(resolve(modules), "_resolver.js"));
const YAML = require("yaml");

// apiVersion "apps/v1" -> module "kubernetes-models/apps/v1"; "v1" -> "kubernetes-models/v1".
function modelClass(apiVersion, kind) {
  if (typeof apiVersion !== "string" || !/^([a-z0-9.-]+\/)?v[0-9]+((alpha|beta)[0-9]+)?$/.test(apiVersion)) {
    return { error: `apiVersion ${JSON.stringify(apiVersion)} is not GROUP/VERSION` };
  }
  let module;
  try {
    module = require(`kubernetes-models/${apiVersion}`);
  } catch {
    return { error: `unknown apiVersion ${apiVersion}` };
  }
  const Model = typeof kind === "string" ? module[kind] : undefined;
  if (typeof Model !== "function" || Model.kind !== kind || Model.apiVersion !== apiVersion) {
    return { error: `unknown kind ${JSON.stringify(kind)} in ${apiVersion}` };
  }
  return { Model };
}

// Wraps a JSON value so that validation records, per object, the properties its schema looked
// at and whether it enumerated the keys (a map such as labels or ConfigMap data).
function track(value, seen) {
  if (value === null || typeof value !== "object") return value;
  const read = new Set();
  const entry = { value, read, enumerated: false };
  seen.push(entry);
  const wrapped = Array.isArray(value) ? value.map((v) => track(v, seen)) : {};
  if (!Array.isArray(value)) {
    for (const [k, v] of Object.entries(value)) wrapped[k] = track(v, seen);
  }
  entry.wrapped = wrapped;
  return new Proxy(wrapped, {
    get(target, key, receiver) {
      if (typeof key === "string") read.add(key);
      return Reflect.get(target, key, receiver);
    },
    has(target, key) {
      if (typeof key === "string") read.add(key);
      return Reflect.has(target, key);
    },
    ownKeys(target) {
      entry.enumerated = true;
      return Reflect.ownKeys(target);
    },
  });
}

// Every property of a (non-map) object that the schema never looked at, with its path.
function unknownFields(value, path, seen, out) {
  if (value === null || typeof value !== "object") return;
  const entry = seen.get(value);
  if (Array.isArray(value)) {
    value.forEach((v, i) => unknownFields(v, `${path}/${i}`, seen, out));
    return;
  }
  for (const [k, v] of Object.entries(value)) {
    if (entry && !entry.enumerated && !entry.read.has(k)) out.push(`${path}/${k}: unknown field`);
    unknownFields(v, `${path}/${k}`, seen, out);
  }
}

function validateObject(doc) {
  if (doc === null || typeof doc !== "object" || Array.isArray(doc)) return ["not a mapping"];
  const { Model, error } = modelClass(doc.apiVersion, doc.kind);
  if (error) return [error];
  const problems = [];
  // Building the model applies its defaults (apiVersion, kind); its validate() runs the API
  // schema's compiled validator on whatever `this` is, here the tracked plain data.
  const data = new Model(doc).toJSON();
  const entries = [];
  const tracked = track(data, entries);
  try {
    Model.prototype.validate.call(tracked);
  } catch (e) {
    problems.push(String(e.message ?? e).replace(/\s+/g, " ").trim());
    return problems;  // an invalid object's unread fields say nothing more
  }
  const seen = new Map(entries.map((e) => [e.value, e]));
  unknownFields(data, "", seen, problems);
  if (!doc.metadata || typeof doc.metadata.name !== "string" || doc.metadata.name === "") {
    problems.push("metadata.name: required");
  }
  return problems;
}

const kustomizationKeys = new Set([
  "apiVersion", "kind", "namespace", "namePrefix", "nameSuffix", "labels", "commonLabels",
  "commonAnnotations", "resources", "components", "images", "configMapGenerator",
  "secretGenerator", "generatorOptions", "patches", "replicas", "replacements",
]);

function validateKustomization(file, doc) {
  const problems = [];
  if (doc?.apiVersion !== "kustomize.config.k8s.io/v1beta1" || doc?.kind !== "Kustomization") {
    problems.push("not a kustomize.config.k8s.io/v1beta1 Kustomization");
    return problems;
  }
  for (const key of Object.keys(doc)) {
    if (!kustomizationKeys.has(key)) problems.push(`${key}: unknown field`);
  }
  const dir = dirname(file);
  const listed = new Set();
  for (const r of doc.resources ?? []) {
    if (typeof r !== "string") {
      problems.push(`resources: ${JSON.stringify(r)} is not a path`);
      continue;
    }
    listed.add(r);
    if (!existsSync(join(dir, r))) problems.push(`resources: ${r} does not exist`);
  }
  for (const f of readdirSync(dir)) {
    if (f.endsWith(".yaml") && f !== "kustomization.yaml" && !listed.has(f)) {
      problems.push(`${f} is beside it but not in resources`);
    }
  }
  for (const image of doc.images ?? []) {
    if (typeof image?.name !== "string") problems.push("images: an entry without a name");
  }
  return problems;
}

// Problems of one file: "file[#doc] message".
function validateFile(file) {
  const text = readFileSync(file, "utf8");
  const out = [];
  let docs;
  try {
    // YAML 1.1, as kubectl reads manifests (0440 is octal there, yes/no are booleans).
    docs = YAML.parseAllDocuments(text, { version: "1.1", uniqueKeys: true });
  } catch (e) {
    return [`${file}: ${e.message}`];
  }
  docs.forEach((d, i) => {
    const where = docs.length > 1 ? `${file}#${i + 1}` : file;
    for (const e of d.errors) out.push(`${where}: YAML: ${e.message.split("\n")[0]}`);
    if (d.errors.length > 0) return;
    const doc = d.toJS({ maxAliasCount: 0 });
    if (doc === null || doc === undefined) return;  // an empty document (a trailing ---)
    const problems = basename(file) === "kustomization.yaml"
      ? validateKustomization(file, doc)
      : validateObject(doc);
    const name = doc?.metadata?.name ? ` ${doc.kind}/${doc.metadata.name}` : "";
    for (const p of problems) out.push(`${where}${name}: ${p}`);
  });
  if (docs.length === 0) out.push(`${file}: no YAML document`);
  return out;
}

const files = [];
for (const p of paths) {
  if (statSync(p).isDirectory()) {
    for (const f of readdirSync(p).sort()) if (f.endsWith(".yaml") || f.endsWith(".yml")) files.push(join(p, f));
  } else {
    files.push(p);
  }
}
if (files.length === 0) {
  console.error("validate: no manifest found in " + paths.join(" "));
  process.exit(1);
}

let failures = 0;
for (const file of files) {
  const problems = validateFile(file);
  if (!expectFail) {
    for (const p of problems) console.log(p);
    if (problems.length > 0) ++failures;
    continue;
  }
  const expect = /^# expect: (.+)$/m.exec(readFileSync(file, "utf8"))?.[1]?.trim();
  if (problems.length === 0) {
    console.log(`${file}: accepted, but it is broken on purpose (expected: ${expect ?? "a problem"})`);
    ++failures;
  } else if (expect && !problems.some((p) => p.includes(expect))) {
    console.log(`${file}: rejected, but not for "${expect}": ${problems.join("; ")}`);
    ++failures;
  } else {
    const first = problems[0].length > 200 ? `${problems[0].slice(0, 200)}...` : problems[0];
    console.log(`rejected as expected: ${first}`);
  }
}
const what = expectFail ? "broken manifests rejected" : "manifests valid";
console.log(`validate: ${files.length - failures} of ${files.length} ${what}`);
process.exit(failures === 0 ? 0 : 1);
