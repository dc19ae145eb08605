// Strings: echo quotes without escaping, str() concatenates, unicode counts code points.
echo("plain", "with \"quotes\"", "back\\slash", "tab\there");
echo(str("a", 1, [1, "b"], undef, true, 2.5), str(), str("x"));
echo(len("héllo"), "héllo"[1], chr(65), chr([72, 105]), chr([65:67]), ord("é"), ord("😀"));
echo(["a", ["b", "c"]], str(["a"]), "\x41\u00e9\U01F600");
echo(search("a", "abcdabcd"), search("a", "abcdabcd", 0), search("abc", "aabbcc", 2));
echo(search(3, [[1, 2], [3, 4], [5, 3]]), search([1, 5], [[1, 2], [3, 4], [5, 3]]), search(3, [["a", 1], ["b", 3]], 0, 1));
echo("abc" < "abd", "b" > "abc", "a" == "a", "a" != "b");
