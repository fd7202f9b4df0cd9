-- Neovim's built-in LSP client against `hpn lsp` (run by neovim_test.sh,
-- after the init.lua it extracted from docs/editors.md): opens a domain
-- with an error, waits for that setup to attach a client named hpn, then
-- for the diagnostic, asks for hover and definition, and writes what it got
-- to $HPN_OUT, one fact per line. It starts no client of its own.
local file, out = os.getenv("HPN_FILE"), os.getenv("HPN_OUT")
local lines = {}
local function say(s) table.insert(lines, s) end
-- The clients attached to a buffer (vim.lsp.get_clients from 0.10 on).
local function clients_of(buf)
  if vim.lsp.get_clients then return vim.lsp.get_clients({ bufnr = buf }) end
  return vim.lsp.buf_get_clients(buf)
end
local ok, err = pcall(function()
  vim.cmd("edit " .. file)
  local buf = vim.api.nvim_get_current_buf()
  say("filetype " .. vim.bo[buf].filetype)
  local client = nil
  vim.wait(10000, function()
    for _, c in pairs(clients_of(buf)) do
      if c.name == "hpn" then client = c end
    end
    return client ~= nil
  end, 50)
  say("attached " .. (client and client.name or "none"))
  assert(client, "the documented setup attached no client named hpn")
  local got = vim.wait(10000, function() return #vim.diagnostic.get(buf) > 0 end, 50)
  say("diagnostics " .. tostring(got))
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    say(string.format("diagnostic %d:%d %s %s", d.lnum + 1, d.col + 1, tostring(d.code or (d.user_data and d.user_data.lsp and d.user_data.lsp.code)), d.message))
  end
  local uri = vim.uri_from_bufnr(buf)
  -- Hover over the fluent Clean in `achieves Clean(O)` (line 10, column 13).
  local h = client.request_sync("textDocument/hover", { textDocument = { uri = uri }, position = { line = 9, character = 12 } }, 5000, buf)
  local value = h and h.result and h.result.contents and h.result.contents.value or "none"
  say("hover " .. value:gsub("\n", " | "))
  -- Definition of the parameter O used in `Clean(O)`.
  local d = client.request_sync("textDocument/definition", { textDocument = { uri = uri }, position = { line = 9, character = 17 } }, 5000, buf)
  local r = d and d.result
  if r and r[1] then r = r[1] end
  say("definition " .. (r and r.range and string.format("%d:%d", r.range.start.line + 1, r.range.start.character + 1) or "none"))
  client.stop()
end)
if not ok then say("error " .. tostring(err)) end
vim.fn.writefile(lines, out)
vim.cmd("qa!")
