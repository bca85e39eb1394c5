# placeholder until the IDL lands
