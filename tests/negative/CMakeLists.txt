# negative
