; nvim-treesitter's captures: the lines inside `{ … }` are indented, the `}` goes back.
(block) @indent.begin
(block "}" @indent.end)
"}" @indent.branch
