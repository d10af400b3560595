/** The link to the rotation converter that every page's footer and the home page show (web/app/site-header.js, home.js). */
export const STRINGS = {
  'converter.link': { fr: 'Convertisseur de rotations', en: 'Rotation converter' },
  'converter.homeLink': {
    fr: 'Une rotation à convertir ? Le convertisseur lit toutes ses formes, dans toutes les conventions.',
    en: 'A rotation to convert? The converter reads it in every form and every convention.',
  },
};
