; Capture names are nvim-treesitter's (Zed reads the same; the README says how Helix maps them).

(comment) @comment

"asmrep" @keyword
"use" @keyword.import
"with" @keyword

; `layout { … }`, `pattern half { … }`
(section name: (identifier) @type)
(definition kind: (identifier) @type)
(definition name: (identifier) @constant)

(field name: (identifier) @property)

; A bare word as a value is an enum value (`running`) or a definition's name (`NF`); the words
; before it name a module (`std::bonds::`).
(path namespace: (identifier) @module)
(path name: (identifier) @constant)

(number) @number
(unit) @type.builtin

(string) @string

["=" ".." "x" "×"] @operator
"::" @punctuation.delimiter
["{" "}"] @punctuation.bracket
