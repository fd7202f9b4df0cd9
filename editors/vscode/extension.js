// The VS Code client of `hpn lsp`: starts the server for .hpn (and, when
// asked, .pddl) files, restarts it on request, and solves the problem in
// the active editor into an output channel.
"use strict";
const vscode = require("vscode");
const { LanguageClient, TransportKind } = require("vscode-languageclient/node");
const { execFile } = require("child_process");

let client;

function start(context) {
  const config = vscode.workspace.getConfiguration("hpn");
  const command = config.get("path", "hpn");
  const selector = [{ scheme: "file", language: "hpn" }];
  if (config.get("pddl", false)) selector.push({ scheme: "file", language: "pddl" });
  client = new LanguageClient("hpn", "hpn language server",
    { command, args: ["lsp"], transport: TransportKind.stdio },
    { documentSelector: selector });
  client.start();
  context.subscriptions.push({ dispose: () => client && client.stop() });
}

function activate(context) {
  start(context);
  const output = vscode.window.createOutputChannel("hpn");
  context.subscriptions.push(vscode.commands.registerCommand("hpn.restart", async () => {
    if (client) await client.stop();
    start(context);
  }));
  context.subscriptions.push(vscode.commands.registerCommand("hpn.solve", () => {
    const editor = vscode.window.activeTextEditor;
    if (!editor) return;
    const problem = editor.document.fileName;
    const command = vscode.workspace.getConfiguration("hpn").get("path", "hpn");
    execFile(command, ["solve", "--tree", domainFor(problem), problem], { timeout: 600000 }, (err, stdout, stderr) => {
      output.clear();
      output.append(stdout + stderr);
      output.show(true);
    });
  }));
}

// DOMAIN.hpn or domain.hpn beside the problem, after its `problem NAME for DOMAIN` line.
function domainFor(problem) {
  const fs = require("fs");
  const path = require("path");
  const text = fs.readFileSync(problem, "utf8");
  const m = /problem\s+\S+\s+for\s+([A-Za-z_][A-Za-z0-9_]*)/.exec(text);
  const dir = path.dirname(problem);
  if (m && fs.existsSync(path.join(dir, m[1] + ".hpn"))) return path.join(dir, m[1] + ".hpn");
  return path.join(dir, "domain.hpn");
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
