"""Seeds of the `lsp` fuzz target: for each rule file, one session as a client would send it
(initialize, open, requests of every kind at a few positions, an edit, more requests,
shutdown, exit), the messages separated by NUL (the target frames each one); once without a
model and once with the compile tests' ElemRep as the preview model, so that the compiler's
diagnostics and the preview are reached too.

usage: seed_lsp.py CORPUS_DIR RULE_FILE...
"""

import hashlib
import json
import pathlib
import sys

MODEL = pathlib.Path("tests/compile/door_to_floor/elem.json").resolve()
URI = "file:///nonexistent/asmrep-fuzz/rules.asm"


def session(text, model):
    lines = text.split("\n")
    ids = iter(range(1, 1000))
    messages = []

    def notify(method, params):
        messages.append({"jsonrpc": "2.0", "method": method, "params": params})

    def request(method, params):
        messages.append({"jsonrpc": "2.0", "id": next(ids), "method": method, "params": params})

    options = {"preview": {"model": str(model)}} if model else None
    request("initialize", {"processId": None, "rootUri": None, "capabilities": {},
                           "initializationOptions": options})
    notify("initialized", {})
    notify("textDocument/didOpen", {"textDocument": {
        "uri": URI, "languageId": "asmrep", "version": 1, "text": text}})
    doc = {"uri": URI}
    # A position on a few lines, at the first word (where names and values are).
    places = []
    for number, line in enumerate(lines):
        if line.strip() and number % 3 == 0:
            places.append({"line": number, "character": len(line) - len(line.lstrip()) + 1})
    end = {"line": len(lines), "character": 0}
    for at in places[:4]:
        request("textDocument/hover", {"textDocument": doc, "position": at})
        request("textDocument/completion", {"textDocument": doc, "position": at})
        request("textDocument/definition", {"textDocument": doc, "position": at})
        request("textDocument/references", {"textDocument": doc, "position": at,
                                            "context": {"includeDeclaration": True}})
        request("textDocument/prepareRename", {"textDocument": doc, "position": at})
        request("textDocument/rename", {"textDocument": doc, "position": at, "newName": "x"})
    whole = {"start": {"line": 0, "character": 0}, "end": end}
    for method, params in [
        ("textDocument/documentSymbol", {}),
        ("textDocument/foldingRange", {}),
        ("textDocument/semanticTokens/full", {}),
        ("textDocument/inlayHint", {"range": whole}),
        ("textDocument/formatting", {"options": {"tabSize": 4, "insertSpaces": True}}),
        ("textDocument/codeAction", {"range": whole, "context": {"diagnostics": []}}),
        ("asmrep/preview", {}),
    ]:
        request(method, {"textDocument": doc, **params})
    at = places[-1] if places else {"line": 0, "character": 0}
    notify("textDocument/didChange", {
        "textDocument": {"uri": URI, "version": 2},
        "contentChanges": [{"range": {"start": at, "end": at}, "text": "head_joint = 10 mm\n"}]})
    request("textDocument/hover", {"textDocument": doc, "position": at})
    request("textDocument/codeAction", {"textDocument": doc, "range": {"start": at, "end": at},
                                        "context": {"diagnostics": []}})
    request("shutdown", None)
    notify("exit", None)
    return b"\0".join(json.dumps(m, ensure_ascii=False).encode() for m in messages)


def main():
    corpus = pathlib.Path(sys.argv[1])
    for name in sys.argv[2:]:
        text = pathlib.Path(name).read_text()
        for model in (None, MODEL):
            data = session(text, model)
            (corpus / hashlib.sha1(data).hexdigest()).write_bytes(data)


main()
