# placeholder: links arrive with issue 3
