-- SPDX-License-Identifier: Apache-2.0
-- A real editor as the client: neovim's built-in LSP client (0.7) drives
-- `biimaps lsp` on a copy of plans/harbour-inspection.xml with one unused
-- definition added. Run by tests/lsp/neovim_test.sh; every wait has a
-- timeout, and any failure quits with a non-zero status.
local bin = os.getenv('BIIMAPS')
local plan = os.getenv('PLAN')
local TIMEOUT = 30000

local function fail(message)
  io.stderr:write('FAIL: ' .. message .. '\n')
  vim.cmd('cquit 1')
end

local function ok(message)
  io.stdout:write('ok: ' .. message .. '\n')
end

-- The 0-based line and UTF-16 column of the first `text` in the buffer,
-- plus `skip` characters.
local function find(buf, text, skip)
  for i, line in ipairs(vim.api.nvim_buf_get_lines(buf, 0, -1, false)) do
    local col = line:find(text, 1, true)
    if col then
      return { line = i - 1, character = col - 1 + (skip or 0) }
    end
  end
  fail('text not found: ' .. text)
end

vim.cmd('edit ' .. plan)
local buf = vim.api.nvim_get_current_buf()
local id = vim.lsp.start_client({
  name = 'biimaps',
  cmd = { bin, 'lsp', '--deep-delay', '100' },
  root_dir = vim.fn.fnamemodify(plan, ':h'),
})
if not id then fail('start_client') end
vim.lsp.buf_attach_client(buf, id)
local client = vim.lsp.get_client_by_id(id)
if not vim.wait(TIMEOUT, function() return client.initialized end, 20) then
  fail('no initialize response')
end
ok('initialized')

local function codes()
  local out = {}
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    table.insert(out, d.code)
  end
  table.sort(out)
  return table.concat(out, ' ')
end

if not vim.wait(TIMEOUT, function() return codes() ~= '' end, 20) then
  fail('no diagnostics')
end
if codes() ~= 'BIM107' then fail('diagnostics: ' .. codes()) end
local d = vim.diagnostic.get(buf)[1]
if d.source ~= 'biimaps' or d.severity ~= vim.diagnostic.severity.WARN or
    d.lnum ~= find(buf, 'name="spare"').line then
  fail('diagnostic: ' .. vim.inspect(d))
end
ok('diagnostics: ' .. codes())

local uri = vim.uri_from_bufnr(buf)
local function at(position, extra)
  local params = { textDocument = { uri = uri }, position = position }
  for k, v in pairs(extra or {}) do params[k] = v end
  return params
end
local function request(method, params)
  local response, err = client.request_sync(method, params, TIMEOUT, buf)
  if not response then fail(method .. ': ' .. tostring(err)) end
  if response.err then fail(method .. ': ' .. vim.inspect(response.err)) end
  return response.result
end

-- Hover on a goal.
local hover = request('textDocument/hover',
  at(find(buf, 'name="Approach Contact"', 8)))
local text = hover.contents.value
if not text:find('**goal** `Approach Contact`', 1, true) or
    not text:find('effective priority', 1, true) then
  fail('hover: ' .. text)
end
ok('hover')

-- Definition from a reference, then every use.
local ref = find(buf, 'ref="Approach Contact"', 7)
local def = request('textDocument/definition', at(ref))
local decl = find(buf, 'name="Approach Contact"', 6)
if def.range.start.line ~= decl.line or
    def.range.start.character ~= decl.character then
  fail('definition: ' .. vim.inspect(def))
end
ok('definition')

local refs = request('textDocument/references',
  at(ref, { context = { includeDeclaration = true } }))
if #refs ~= 2 then fail('references: ' .. vim.inspect(refs)) end
ok('references: ' .. #refs)

-- Rename refuses a clash, then renames every use; the buffer changes and
-- the server, told of the edit incrementally, still finds no new error.
local clash, clash_err = client.request_sync('textDocument/rename',
  at(ref, { newName = 'Film Contact' }), TIMEOUT, buf)
if not clash or not clash.err or not clash.err.message:find('BIM101') then
  fail('rename onto a clash: ' .. vim.inspect(clash or clash_err))
end
local edit = request('textDocument/rename', at(ref, { newName = 'Close In' }))
vim.lsp.util.apply_workspace_edit(edit, client.offset_encoding)
local whole = table.concat(vim.api.nvim_buf_get_lines(buf, 0, -1, false), '\n')
local _, uses = whole:gsub('"Close In"', '')
if uses ~= 2 or whole:find('Approach Contact"', 1, true) then
  fail('rename left ' .. uses .. ' uses')
end
local moved = request('textDocument/references',
  at(find(buf, 'ref="Close In"', 7), { context = { includeDeclaration = true } }))
if #moved ~= 2 then fail('references after rename: ' .. vim.inspect(moved)) end
ok('rename')

-- Completion of goal names inside ref="...".
local pos = find(buf, 'ref="Close In"', 5)
local items = request('textDocument/completion', at(pos))
items = items.items or items
local labels = {}
for _, item in ipairs(items) do labels[item.label] = true end
if not labels['Close In'] or not labels['Film Contact'] then
  fail('completion: ' .. vim.inspect(labels))
end
ok('completion: ' .. #items .. ' items')

-- An edit that breaks a reference: diagnostics follow the typing.
local line = find(buf, 'ref="Close In"', 5)
vim.api.nvim_buf_set_text(buf, line.line, line.character, line.line,
  line.character + 1, { 'X' })
if not vim.wait(TIMEOUT, function() return codes():find('BIM103') end, 20) then
  fail('no BIM103 after the edit: ' .. codes())
end
ok('diagnostics after an edit: ' .. codes())

vim.lsp.stop_client(id)
vim.wait(5000, function() return vim.lsp.client_is_stopped(id) end, 20)
ok('all')
vim.cmd('qall!')
