// The asmrep extension: starts the `asm-lsp` language server for `.asm` rule files, shows a
// live preview of the compiled wall beside the editor, and opens the wall in 3D (the page of
// `asmc view`). All language knowledge lives in the server and asmc; this file only wires VS
// Code to them.
import { execFile } from "child_process";
import * as fs from "fs";
import * as os from "os";
import * as path from "path";
import * as vscode from "vscode";
import { LanguageClient, LanguageClientOptions, ServerOptions, TransportKind } from "vscode-languageclient/node";

let client: LanguageClient | undefined;

/** The answer of the server's `asmrep/preview` request. */
interface PreviewResult {
  svg?: string;
  /** The task spec's JSON, asked for with `spec: true`. */
  spec?: string;
  units?: number;
  cut?: number;
  courses?: number;
  message?: string;
}

export async function activate(context: vscode.ExtensionContext): Promise<void> {
  client = createClient(context);
  await client.start();

  context.subscriptions.push(
    vscode.commands.registerCommand("asmrep.showPreview", () => Preview.show(context)),
    vscode.commands.registerCommand("asmrep.openViewer", () => openViewer(context)),
    vscode.commands.registerCommand("asmrep.restartServer", async () => {
      await client?.restart();
    }),
    vscode.workspace.onDidChangeConfiguration(async (event) => {
      if (event.affectsConfiguration("asmrep.server.path")) {
        await client?.stop();
        client = createClient(context);
        await client.start();
      } else if (event.affectsConfiguration("asmrep.preview")) {
        await client?.sendNotification("workspace/didChangeConfiguration", { settings: settings() });
        Preview.current?.refresh();
      }
    }),
  );
}

export async function deactivate(): Promise<void> {
  await client?.stop();
}

/** The program `setting` names, else the one bundled under `server/`, else `name` on the PATH. */
function toolPath(context: vscode.ExtensionContext, setting: string, name: string): string {
  const configured = vscode.workspace.getConfiguration("asmrep").get<string>(setting, "");
  if (configured) {
    return configured;
  }
  const exe = process.platform === "win32" ? `${name}.exe` : name;
  const bundled = context.asAbsolutePath(path.join("server", exe));
  return fs.existsSync(bundled) ? bundled : exe;
}

function serverPath(context: vscode.ExtensionContext): string {
  return toolPath(context, "server.path", "asm-lsp");
}

function settings(): Record<string, unknown> {
  const config = vscode.workspace.getConfiguration("asmrep");
  return { preview: { model: config.get("preview.model", ""), wall: config.get("preview.wall", "") } };
}

function createClient(context: vscode.ExtensionContext): LanguageClient {
  const command = serverPath(context);
  const serverOptions: ServerOptions = {
    run: { command, transport: TransportKind.stdio },
    debug: { command, transport: TransportKind.stdio },
  };
  const clientOptions: LanguageClientOptions = {
    // The rules, and the project file (checked and completed by the server, whatever TOML
    // extension colours it).
    documentSelector: [{ language: "asmrep" }, { pattern: "**/asmrep.toml" }],
    initializationOptions: settings(),
    synchronize: { fileEvents: vscode.workspace.createFileSystemWatcher("**/{asmrep.toml,*.asm,*.ifc}") },
  };
  return new LanguageClient("asmrep", "asmrep rules", serverOptions, clientOptions);
}

/** One webview beside the editor showing the wall the active rule file compiles to. */
class Preview {
  static current: Preview | undefined;
  private timer: NodeJS.Timeout | undefined;

  private constructor(
    private readonly panel: vscode.WebviewPanel,
    private document: vscode.TextDocument,
  ) {
    const subscriptions = [
      vscode.workspace.onDidChangeTextDocument((event) => {
        if (event.document === this.document) {
          this.scheduleRefresh();
        }
      }),
      vscode.window.onDidChangeActiveTextEditor((editor) => {
        if (editor?.document.languageId === "asmrep") {
          this.document = editor.document;
          this.refresh();
        }
      }),
    ];
    panel.onDidDispose(() => {
      subscriptions.forEach((s) => s.dispose());
      Preview.current = undefined;
    });
  }

  static show(context: vscode.ExtensionContext): void {
    const editor = vscode.window.activeTextEditor;
    if (!editor || editor.document.languageId !== "asmrep") {
      void vscode.window.showInformationMessage("Open an asmrep rule file (.asm) to preview its wall.");
      return;
    }
    if (Preview.current) {
      Preview.current.document = editor.document;
      Preview.current.panel.reveal(vscode.ViewColumn.Beside, true);
    } else {
      const panel = vscode.window.createWebviewPanel("asmrep.preview", "Wall preview", {
        viewColumn: vscode.ViewColumn.Beside,
        preserveFocus: true,
      });
      context.subscriptions.push(panel);
      Preview.current = new Preview(panel, editor.document);
    }
    Preview.current.refresh();
  }

  /** Typing fast should not queue a compile per keystroke. */
  private scheduleRefresh(): void {
    if (this.timer) {
      clearTimeout(this.timer);
    }
    this.timer = setTimeout(() => this.refresh(), 250);
  }

  async refresh(): Promise<void> {
    if (!client) {
      return;
    }
    const uri = this.document.uri.toString();
    try {
      const result = await client.sendRequest<PreviewResult>("asmrep/preview", { textDocument: { uri } });
      this.panel.webview.html = render(result);
    } catch (error) {
      this.panel.webview.html = render({ message: String(error) });
    }
  }
}

function escapeHtml(text: string): string {
  return text.replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c] ?? c);
}

function render(result: PreviewResult): string {
  const counts =
    result.units === undefined ? "" : `<p>${result.units} units (${result.cut ?? 0} cut), ${result.courses ?? 0} courses</p>`;
  const body = result.svg ?? `<p>${escapeHtml(result.message ?? "No preview: associate a model with this rule file.")}</p>`;
  // The SVG comes from our own renderer; scripts stay disabled in the webview.
  return `<!DOCTYPE html><html><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src data:; style-src 'unsafe-inline';">
<style>body{background:#fff;color:#222;font-family:sans-serif} svg{max-width:100%;height:auto}</style></head>
<body>${counts}${body}</body></html>`;
}

let viewer: vscode.WebviewPanel | undefined;

/**
 * Opens (or refreshes) the 3D view of the active rule file's wall: the server compiles the
 * document as the preview does and hands over the task spec; `asmc view` makes the page, which
 * needs no network and runs only its own two scripts (its Content-Security-Policy).
 */
async function openViewer(context: vscode.ExtensionContext): Promise<void> {
  const editor = vscode.window.activeTextEditor;
  if (!editor || editor.document.languageId !== "asmrep" || !client) {
    void vscode.window.showInformationMessage("Open an asmrep rule file (.asm) to see its wall in 3D.");
    return;
  }
  const result = await client.sendRequest<PreviewResult>("asmrep/preview", {
    textDocument: { uri: editor.document.uri.toString() },
    spec: true,
  });
  if (result.spec === undefined) {
    void vscode.window.showWarningMessage(`No 3D view: ${result.message ?? "the wall was not laid"}`);
    return;
  }
  let html: string;
  try {
    html = await asmcView(toolPath(context, "asmc.path", "asmc"), result.spec);
  } catch (error) {
    void vscode.window.showErrorMessage(`asmc view failed: ${error instanceof Error ? error.message : String(error)}`);
    return;
  }
  if (!viewer) {
    viewer = vscode.window.createWebviewPanel(
      "asmrep.viewer",
      "Wall in 3D",
      { viewColumn: vscode.ViewColumn.Beside, preserveFocus: true },
      { enableScripts: true, localResourceRoots: [] },
    );
    viewer.onDidDispose(() => (viewer = undefined));
    context.subscriptions.push(viewer);
  }
  viewer.title = `3D: ${path.basename(editor.document.fileName)}`;
  viewer.webview.html = html;
  viewer.reveal(vscode.ViewColumn.Beside, true);
}

/** The page `asmc view` makes of a task spec, written to a temporary file for it. */
async function asmcView(asmc: string, spec: string): Promise<string> {
  const dir = await fs.promises.mkdtemp(path.join(os.tmpdir(), "asmrep-view-"));
  try {
    const file = path.join(dir, "spec.json");
    await fs.promises.writeFile(file, spec);
    return await new Promise<string>((resolve, reject) => {
      execFile(asmc, ["view", file, "-o", "-"], { maxBuffer: 1 << 30 }, (error, stdout, stderr) =>
        error ? reject(new Error(stderr.trim() || error.message)) : resolve(stdout),
      );
    });
  } finally {
    await fs.promises.rm(dir, { recursive: true, force: true });
  }
}
