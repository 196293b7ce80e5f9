/**
 * @file The asmrep rule language (`.asm`), version 1.
 *
 * It follows the language's own lexer and parser (lang/src/syntax/): one fact per line, so line
 * ends are tokens and a fact ends at one, before a `}` on its line or at the end of the file.
 * Names of sections and fields, and which value each field takes, are left to the checker, as
 * the parser leaves them: a typo is still a well-formed tree, which editors keep highlighting.
 * What the language fixes in its form is fixed here: the version `1` of the header, `use` at the
 * top only, the five units, a size of three dimensions.
 */

/// <reference types="tree-sitter-cli/dsl" />
// @ts-check

// A number written against letters (`2DF`, the DIN format) is a name, unless the letters are a
// unit (`10mm` is a number and its unit): the lexer's rule. A regular expression has no
// look-ahead, so it spells out the letters that are not `mm`, `cm`, `m`, `in` or `ft`.
const WORD = '[A-Za-z0-9_]';
const DIGIT_NAME = new RegExp(
  '[0-9]+(' +
    [
      '[A-Za-ln-z_]', // one letter, not `m`
      `[A-Zabd-eg-hj-ln-z_]${WORD}+`, // two or more, not starting like a unit
      `m[A-Za-ln-z0-9_]${WORD}*`,
      `mm${WORD}+`,
      `c[A-Za-ln-z0-9_]${WORD}*`,
      `cm${WORD}+`,
      `i[A-Za-mo-z0-9_]${WORD}*`,
      `in${WORD}+`,
      `f[A-Za-su-z0-9_]${WORD}*`,
      `ft${WORD}+`,
    ].join('|') +
    ')',
);

module.exports = grammar({
  name: 'asmrep',

  // Line ends are not here: they end facts. A byte-order mark is skipped, as the lexer does.
  extras: $ => [/[ \t]/, /\uFEFF/, $.comment],

  word: $ => $.identifier,

  rules: {
    // Lines; blank ones anywhere. The header, on the first line that is not blank, is left
    // optional as the checker leaves it (a warning): a new file without it still highlights.
    source_file: $ => seq(
      repeat($._newline),
      optional(seq(
        choice($.header, $._top_item),
        repeat(seq($._newline, optional($._top_item))),
      )),
    ),

    // The one version this grammar reads, as the checker reads one.
    header: $ => seq('asmrep', field('version', alias('1', $.number))),

    _top_item: $ => choice($.use, $._entry),

    use: $ => seq('use', field('target', choice($.path, $.string))),

    _entry: $ => choice($.field, $.section, $.definition),

    // `bond = running`
    field: $ => seq(field('name', $.identifier), '=', field('value', $._value)),

    // `layout { … }`
    section: $ => seq(field('name', $.identifier), field('body', $.block)),

    // `pattern half { … }`, `block clay = block_base with { … }`
    definition: $ => seq(
      field('kind', $.identifier),
      field('name', $.identifier),
      choice(field('body', $.block), seq('=', field('value', $._value))),
    ),

    // The last fact may stand before the `}` on its line: `with { head_joint = 12 mm }`.
    block: $ => seq(
      '{',
      optional($._entry),
      repeat(seq($._newline, optional($._entry))),
      '}',
    ),

    _value: $ => choice($._quantity, $.string, $.path, $.preset, $.size, $.range),

    _quantity: $ => choice($.number, $.length),

    // `10 mm`, `10mm`, `7-5/8 in`
    length: $ => seq(field('number', $.number), field('unit', $.unit)),

    unit: _ => choice('mm', 'cm', 'm', 'in', 'ft'),

    // `240 mm x 115 mm x 71 mm`; `×` works too.
    size: $ => seq($._quantity, $._times, $._quantity, $._times, $._quantity),
    _times: _ => choice('x', '×'),

    // `10 mm .. 16 mm`
    range: $ => seq(field('min', $._quantity), '..', field('max', $._quantity)),

    // `std::bonds::running with { head_joint = 12 mm }`
    preset: $ => seq(field('base', $.path), 'with', field('overrides', $.block)),

    // `NF`, `std::formats::NF`
    path: $ => seq(
      repeat(seq(field('namespace', $.identifier), '::')),
      field('name', $.identifier),
    ),

    // A decimal (`12.5`), a fraction (`3/8`) or a mixed number (`7-5/8`).
    number: _ => /-?[0-9]+(\.[0-9]+|\/[0-9]+|-[0-9]+\/[0-9]+)?/,

    // One token, so that a `#` inside quotes is text, not a comment. A backslash takes the next
    // character with it, so `\"` does not close the text (the lexer's rule).
    string: _ => token(seq('"', repeat(choice(/[^"\\\r\n]/, /\\[^\r\n]/)), '"')),

    identifier: _ => token(choice(/[A-Za-z_][A-Za-z0-9_]*/, DIGIT_NAME)),

    comment: _ => token(seq('#', /[^\r\n]*/)),

    // LF, CRLF, and a lone CR as the lexer takes it.
    _newline: _ => /\r\n|\r|\n/,
  },
});
