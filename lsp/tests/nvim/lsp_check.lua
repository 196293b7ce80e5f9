-- Headless LSP check for Neovim 0.7.x (Debian 12), adapted from the shared recipe. It starts
-- the server, opens the file, waits for its diagnostics, asks for a hover at HOVER_AT and for
-- completions at COMPLETE_AT ("line,character", 0-based) and writes all it got as JSON:
--   LSP_CMD=asm-lsp OUT_JSON=out.json HOVER_AT=12,6 COMPLETE_AT=10,17 \
--     nvim --headless --clean -c "luafile lsp_check.lua" file.asm
-- Exits 1 when the server cannot start or something fails.
local function position(name)
  local line, character = assert(os.getenv(name), name .. " not set"):match("(%d+),(%d+)")
  return { line = tonumber(line), character = tonumber(character) }
end

local function main()
  local buf = vim.api.nvim_get_current_buf()
  vim.bo[buf].filetype = "asmrep"
  local published = false
  local client_id = vim.lsp.start_client({
    name = "asm-lsp",
    cmd = { assert(os.getenv("LSP_CMD"), "LSP_CMD not set") },
    root_dir = vim.fn.getcwd(),
    handlers = {
      ["textDocument/publishDiagnostics"] = function(err, res, ctx, cfg)
        vim.lsp.diagnostic.on_publish_diagnostics(err, res, ctx, cfg)
        published = true
      end,
    },
  })
  assert(client_id, "server failed to start")
  vim.lsp.buf_attach_client(buf, client_id)
  local result = { published = vim.wait(10000, function() return published end, 20), diagnostics = {} }
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    local lsp = d.user_data and d.user_data.lsp or {}
    table.insert(result.diagnostics, { lnum = d.lnum, col = d.col, end_lnum = d.end_lnum, end_col = d.end_col,
      severity = d.severity, message = d.message, source = d.source, code = d.code or lsp.code })
  end
  local uri = vim.uri_from_bufnr(buf)
  local hover = { textDocument = { uri = uri }, position = position("HOVER_AT") }
  for _, r in pairs(vim.lsp.buf_request_sync(buf, "textDocument/hover", hover, 5000) or {}) do
    result.hover = r.result
  end
  local complete = { textDocument = { uri = uri }, position = position("COMPLETE_AT") }
  result.completion = {}
  for _, r in pairs(vim.lsp.buf_request_sync(buf, "textDocument/completion", complete, 5000) or {}) do
    local items = r.result and (r.result.items or r.result) or {}
    for _, item in ipairs(items) do
      table.insert(result.completion, item.label)
    end
  end
  local f = assert(io.open(os.getenv("OUT_JSON") or "lsp.json", "w"))
  f:write(vim.fn.json_encode(result)); f:close()
  vim.lsp.stop_client(client_id)
end
local ok, err = pcall(main)
if not ok then io.stderr:write("lsp_check: " .. tostring(err) .. "\n"); vim.cmd("cquit 1") end
vim.cmd("qa!")
