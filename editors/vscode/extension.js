// The sinew extension: starts `sinew lsp` (the `sinew.path` setting) as the language server of
// `.sinew` files. Needs the vscode-languageclient package (`npm install` in this folder).
const vscode = require("vscode");
const { LanguageClient, TransportKind } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration("sinew").get("path") || "sinew";
  const server = { command, args: ["lsp"], transport: TransportKind.stdio };
  client = new LanguageClient(
    "sinew",
    "sinew",
    { run: server, debug: server },
    {
      documentSelector: [{ scheme: "file", language: "sinew" }],
      // The `sinew` section at start (the server ignores `path`), and settings.sinew on
      // every change of it: solve, set, variant, solver, tolerance, threshold (docs/lsp.md).
      initializationOptions: vscode.workspace.getConfiguration("sinew"),
      synchronize: { configurationSection: "sinew" },
    }
  );
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
